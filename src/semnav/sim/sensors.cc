#include "semnav/sim/sensors.h"

#include <algorithm>
#include <cmath>

namespace semnav::sim {

Status LaserNoiseOptions::Validate() const {
  if (!(range_sigma >= 0.0 && range_sigma_per_metre >= 0.0)) {
    return MakeError(ErrorCode::kInvalidArgument, "laser noise sigmas must be >= 0");
  }
  if (!(dropout_probability >= 0.0 && dropout_probability <= 1.0)) {
    return MakeError(ErrorCode::kInvalidArgument, "laser dropout_probability must be in [0, 1]");
  }
  return Status::Ok();
}

Status DepthNoiseOptions::Validate() const {
  if (!(sigma_constant >= 0.0 && sigma_quadratic >= 0.0 && edge_jump > 0.0 && disparity_step >= 0.0)) {
    return MakeError(ErrorCode::kInvalidArgument, "depth noise parameters must be >= 0 (edge_jump > 0)");
  }
  if (!(hole_probability >= 0.0 && hole_probability <= 1.0 && edge_hole_probability >= 0.0 &&
        edge_hole_probability <= 1.0)) {
    return MakeError(ErrorCode::kInvalidArgument, "depth hole probabilities must be in [0, 1]");
  }
  return Status::Ok();
}

msg::LaserScan SimulateLaserScan(const Scene& scene, const LaserSpec& laser, const LaserNoiseOptions& noise,
                                 const Pose2& T_world_base, Time stamp, std::mt19937_64& rng) {
  msg::LaserScan scan;
  scan.header.stamp = stamp;
  scan.header.frame_id = msg::kLaserFrame;
  scan.angle_min = static_cast<float>(-0.5 * laser.fov);
  scan.angle_max = static_cast<float>(0.5 * laser.fov);
  const double increment = laser.fov / (laser.beams - 1);
  scan.angle_increment = static_cast<float>(increment);
  scan.scan_time = static_cast<float>(1.0 / laser.rate);
  scan.range_min = static_cast<float>(laser.min_range);
  scan.range_max = static_cast<float>(laser.max_range);
  const Pose2 T_world_laser = T_world_base * laser.T_base_laser.ToPose2();
  const double z = laser.T_base_laser.translation().z();
  std::vector<double> ideal;
  scene.CastScan(T_world_laser, z, -0.5 * laser.fov, increment, laser.beams, laser.max_range, ideal);
  std::normal_distribution<double> unit(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  scan.ranges.resize(ideal.size());
  for (std::size_t k = 0; k < ideal.size(); ++k) {
    const double dropout = uniform(rng);
    const double n = unit(rng);
    double r = ideal[k];
    if (!std::isfinite(r) || dropout < noise.dropout_probability) {
      r = laser.max_range;
    } else {
      r += (noise.range_sigma + noise.range_sigma_per_metre * r) * n;
      r = std::clamp(r, laser.min_range, laser.max_range - 1e-3);
    }
    scan.ranges[k] = static_cast<float>(r);
  }
  return scan;
}

void ApplyDepthNoise(const DepthNoiseOptions& options, double min_depth, double max_depth, cv::Mat& depth,
                     std::mt19937_64& rng) {
  const cv::Mat ideal = depth.clone();
  const float jump = static_cast<float>(options.edge_jump);
  const float near = static_cast<float>(min_depth), far = static_cast<float>(max_depth);
  // Probabilities as 16-bit thresholds, the sigma model in float: this loop runs for every pixel.
  const auto threshold16 = [](double p) { return static_cast<std::uint32_t>(std::lround(p * 65536.0)); };
  const std::uint32_t hole_threshold = threshold16(options.hole_probability);
  const std::uint32_t edge_hole_threshold = threshold16(options.edge_hole_probability);
  const float sigma_a = static_cast<float>(options.sigma_constant), sigma_b = static_cast<float>(options.sigma_quadratic);
  const float step = static_cast<float>(options.disparity_step);
  const float inverse_step = step > 0.0f ? 1.0f / step : 0.0f;
  // The per-pixel draws come from OpenCV's multiply-with-carry generator (inline, a few cycles),
  // seeded once per image from the simulator's stream, which stays the only seed: mt19937_64 per
  // pixel was a third of this function.
  cv::RNG pixel_rng(rng());
  for (int v = 0; v < depth.rows; ++v) {
    const float* row = ideal.ptr<float>(v);
    const float* up = ideal.ptr<float>(std::max(0, v - 1));
    float* out = depth.ptr<float>(v);
    for (int u = 0; u < depth.cols; ++u) {
      const float z = row[u];
      // Two 32-bit draws per pixel: 16 bits (their low bytes) decide a hole, 4 x 12 bits sum to an
      // approximately Gaussian deviate (Irwin-Hall, scaled to unit variance); a normal_distribution
      // per pixel cost more than the rendering.
      const std::uint32_t r1 = pixel_rng.next();
      const std::uint32_t r2 = pixel_rng.next();
      const std::uint32_t sum = (r1 >> 20) + ((r1 >> 8) & 0xFFF) + (r2 >> 20) + ((r2 >> 8) & 0xFFF);
      const float n = (static_cast<float>(sum) / 4096.0f - 2.0f) * 1.7320508f;
      const std::uint32_t hole = (r1 & 0xFF) << 8 | (r2 & 0xFF);
      if (!(z >= near && z <= far) || hole < hole_threshold) {
        out[u] = 0.0f;
        continue;
      }
      const float left = u > 0 ? row[u - 1] : z;
      const bool edge = std::abs(left - z) > jump || std::abs(up[u] - z) > jump;
      if (edge && (pixel_rng.next() >> 16) < edge_hole_threshold) {
        out[u] = 0.0f;
        continue;
      }
      const float d = z - 0.4f;
      const float noisy = z + (sigma_a + sigma_b * d * d) * n;
      // The sensor measures disparity, proportional to 1/z, in steps: round 1/z to the step grid
      // (+0.5 and truncation: the value is positive, and std::nearbyint is a library call here).
      if (step > 0.0f && noisy > 0.0f) {
        const float steps = std::clamp(inverse_step / noisy + 0.5f, 1.0f, 1e9f);
        out[u] = 1.0f / (static_cast<float>(static_cast<int>(steps)) * step);
      } else {
        out[u] = noisy;
      }
    }
  }
}

}  // namespace semnav::sim
