#include "semnav/projection/class_priors.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace semnav::projection {

std::optional<Eigen::Vector3d> KnownClassSize(const std::string& class_name) {
  static const std::map<std::string, Eigen::Vector3d> kSizes = {
      {"chair", {0.5, 0.5, 0.9}},        {"couch", {1.8, 0.8, 0.8}},   {"tv", {0.6, 0.15, 0.4}},
      {"dining table", {1.4, 0.8, 0.75}}, {"bed", {2.0, 1.5, 0.5}},      {"bottle", {0.08, 0.08, 0.25}},
      {"cup", {0.09, 0.09, 0.1}},        {"keyboard", {0.45, 0.15, 0.03}}, {"laptop", {0.35, 0.25, 0.03}},
      {"potted plant", {0.4, 0.4, 0.7}}, {"book", {0.2, 0.15, 0.04}},   {"person", {0.5, 0.4, 1.7}},
      {"refrigerator", {0.7, 0.7, 1.8}}, {"toilet", {0.4, 0.7, 0.8}},   {"sink", {0.6, 0.5, 0.2}},
      {"bench", {1.2, 0.4, 0.45}},       {"vase", {0.15, 0.15, 0.3}},   {"microwave", {0.5, 0.35, 0.3}},
      {"oven", {0.6, 0.6, 0.9}},         {"clock", {0.3, 0.05, 0.3}},   {"mouse", {0.1, 0.06, 0.04}},
  };
  const auto it = kSizes.find(class_name);
  if (it == kSizes.end()) return std::nullopt;
  return it->second;
}

Eigen::Vector3d DefaultClassSize(const std::string& class_name) {
  return KnownClassSize(class_name).value_or(Eigen::Vector3d(0.4, 0.4, 0.4));
}

namespace {

// Log-distance of `value` outside [lo, hi] in units of `sigma`; a truncated measurement is a lower
// bound of the real extent, so only "too large" counts for it.
double LogExcess(double value, double lo, double hi, bool truncated, double sigma) {
  if (value > hi) return std::log(value / hi) / sigma;
  if (value < lo && !truncated) return std::log(lo / std::max(value, 1e-9)) / sigma;
  return 0.0;
}

}  // namespace

double SizeImplausibility(const std::string& class_name, const msg::BoundingBox2D& box, double depth,
                          const PinholeCamera& camera, const SizePlausibilityOptions& options) {
  const std::optional<Eigen::Vector3d> size = KnownClassSize(class_name);
  if (!options.enabled || !size || !(depth > 0.0)) return 0.0;
  const double a = std::max(size->x(), size->y());
  const double b = std::min(size->x(), size->y());
  const double c = size->z();
  const PinholeIntrinsics& k = camera.intrinsics();
  const double width = box.size_x * depth / k.fx;
  const double height = box.size_y * depth / k.fy;
  const double m = options.border_px;
  const bool cut_u = box.min_x() <= m || box.max_x() >= camera.width() - m;
  const bool cut_v = box.min_y() <= m || box.max_y() >= camera.height() - m;
  const double sigma = std::max(options.log_sigma, 1e-6);
  const double ew = LogExcess(width, b, std::hypot(a, b), cut_u, sigma);
  const double eh = LogExcess(height, c, c + a, cut_v, sigma);
  return ew * ew + eh * eh;
}

namespace {

// Expected extent along the ray of a footprint a x b (a >= b) seen W wide across it, and its variance.
// The object's yaw relative to the ray, theta, is unknown (uniform on [0, pi/2] by symmetry) and its
// scale s log-normal around 1: at theta the footprint spans W = s (a sin(theta) + b cos(theta)) across
// the ray and D = s (a cos(theta) + b sin(theta)) along it. So given W, s = W / g(theta) and each theta
// is weighted by the log-normal density of that scale (the Jacobian 1 / W is the same for every theta).
// Two axis-aligned hypotheses alone (theta = 0 or pi/2) take an oblique view of a table, which is
// wider than either side, for a face-on one and put its centre too near (mono: tables and beds came
// out 0.2-0.27 m short along the ray). A box cut by the image's side measures only a lower bound of
// W: then theta is weighted by P(s >= W / g) and s by its log-normal mean above that bound (the
// truncated moments E[s^n | s >= k] = exp(n^2 sigma^2 / 2) Phi(n sigma - ln(k) / sigma) / Phi(-ln(k) / sigma)).
// Integrated numerically over kThetaSteps midpoints.
std::pair<double, double> ExtentAlongRay(double a, double b, double width, double size_log_sigma, bool truncated) {
  constexpr int kThetaSteps = 32;
  const double sigma = std::max(size_log_sigma, 1e-6);
  const auto upper_tail = [](double x) { return 0.5 * std::erfc(x / std::sqrt(2.0)); };  // 1 - Phi(x)
  double total = 0.0, mean = 0.0, second = 0.0;
  for (int i = 0; i < kThetaSteps; ++i) {
    const double theta = (i + 0.5) * (0.5 * M_PI / kThetaSteps);
    const double across = a * std::sin(theta) + b * std::cos(theta);
    const double depth = a * std::cos(theta) + b * std::sin(theta);
    const double l = std::log(width / across) / sigma;
    double w = std::exp(-0.5 * l * l), s1 = width / across, s2 = s1 * s1;
    if (truncated) {
      w = upper_tail(l);
      if (w < 1e-12) continue;
      s1 = std::exp(0.5 * sigma * sigma) * upper_tail(l - sigma) / w;
      s2 = std::exp(2.0 * sigma * sigma) * upper_tail(l - 2.0 * sigma) / w;
    }
    total += w;
    mean += w * depth * s1;
    second += w * depth * depth * s2;
  }
  if (!(total > 1e-300)) return {width * std::sqrt(b / a), 0.0};  // implausible scale: the geometric mean
  mean /= total;
  return {mean, std::max(0.0, second / total - mean * mean)};
}

}  // namespace

void ShiftSurfaceToCentre(ObjectObservation& observation, const Eigen::Vector3d& camera_position, double lateral_width,
                          double visible_depth, const CentreShiftOptions& options, bool width_truncated) {
  if (!options.enabled) return;
  Eigen::Vector2d direction = (observation.position - camera_position).head<2>();
  if (direction.norm() < 1e-6) return;
  direction.normalize();
  const Eigen::Vector3d prior = DefaultClassSize(observation.class_name);
  const double a = std::max(prior.x(), prior.y());
  const double b = std::min(prior.x(), prior.y());
  const auto [along, spread2] =
      ExtentAlongRay(a, b, std::max(lateral_width, 1e-3), options.size_log_sigma, width_truncated);
  const double shift = std::clamp(0.5 * (along - visible_depth), 0.0, options.max_shift);
  const Eigen::Vector3d d(direction.x(), direction.y(), 0.0);
  observation.position += shift * d;
  const double variance = options.relative_sigma * options.relative_sigma * shift * shift + 0.25 * spread2;
  observation.covariance += variance * d * d.transpose();
}

bool CutBySides(const msg::BoundingBox2D& box, int image_width, const CentreShiftOptions& options) {
  return box.min_x() <= options.border_px || box.max_x() >= image_width - options.border_px;
}

}  // namespace semnav::projection
