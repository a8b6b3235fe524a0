#include "semnav/projection/depth_lookup.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "semnav/core/error.h"

namespace semnav::projection {

std::string DepthLookupOptions::Validate() const {
  if (gaussian_size < 1 || gaussian_size % 2 == 0) return "gaussian_size: must be odd and >= 1";
  if (!(min_valid_weight > 0.0 && min_valid_weight <= 1.0)) return "min_valid_weight: must be in (0, 1]";
  if (!(central_fraction > 0.0 && central_fraction <= 1.0)) return "central_fraction: must be in (0, 1]";
  if (min_valid_pixels < 1) return "min_valid_pixels: must be >= 1";
  if (!(min_depth >= 0.0 && max_depth > min_depth)) return "min_depth/max_depth: need 0 <= min_depth < max_depth";
  if (!(pixel_sigma >= 0.0 && depth_sigma_base >= 0.0 && depth_sigma_quadratic >= 0.0 && model_sigma >= 0.0)) {
    return "pixel_sigma/depth_sigma_*/model_sigma: must be >= 0";
  }
  if (!(cluster.bin_size > 0.0)) return "cluster.bin_size: must be > 0";
  if (max_clusters < 1) return "max_clusters: must be >= 1";
  if (!(size_plausibility.log_sigma > 0.0 && size_plausibility.max_chi2 > 0.0)) {
    return "size_plausibility.log_sigma/max_chi2: must be > 0";
  }
  return {};
}

DepthLookupProjector::DepthLookupProjector(const DepthLookupOptions& options) : options_(options) {
  const std::string problem = options_.Validate();
  SEMNAV_CHECK(problem.empty(), "DepthLookupOptions: " + problem);
  const cv::Mat g = cv::getGaussianKernel(options_.gaussian_size, options_.gaussian_sigma, CV_64F);
  gaussian_weights_ = g * g.t();
}

std::optional<double> DepthLookupProjector::LookupDepth(const msg::BoundingBox2D& box, const cv::Mat& depth_m,
                                                       const DepthTest& plausible) const {
  SEMNAV_CHECK(depth_m.type() == CV_32FC1, "depth image must be CV_32FC1 metres");
  if (options_.method == DepthLookupOptions::Method::kRobustMedian) return RobustMedianDepth(box, depth_m, plausible);
  const std::optional<double> z = GaussianDepth(box, depth_m);
  if (z && plausible && !plausible(*z)) return std::nullopt;
  return z;
}

std::optional<double> DepthLookupProjector::GaussianDepth(const msg::BoundingBox2D& box, const cv::Mat& depth_m) const {
  const int half = options_.gaussian_size / 2;
  const int u0 = static_cast<int>(std::floor(box.center_x));
  const int v0 = static_cast<int>(std::floor(box.center_y));
  double weight_sum = 0.0;
  double depth_sum = 0.0;
  for (int dv = -half; dv <= half; ++dv) {
    for (int du = -half; du <= half; ++du) {
      const int u = u0 + du;
      const int v = v0 + dv;
      if (u < 0 || v < 0 || u >= depth_m.cols || v >= depth_m.rows) continue;
      const float z = depth_m.at<float>(v, u);
      if (!Usable(z)) continue;
      const double w = gaussian_weights_.at<double>(dv + half, du + half);
      weight_sum += w;
      depth_sum += w * z;
    }
  }
  // The kernel sums to 1, so weight_sum is the valid fraction of the window's weight.
  if (weight_sum < options_.min_valid_weight) return std::nullopt;
  return depth_sum / weight_sum;
}

std::optional<double> DepthLookupProjector::RobustMedianDepth(const msg::BoundingBox2D& box, const cv::Mat& depth_m,
                                                             const DepthTest& plausible) const {
  const double hw = 0.5 * options_.central_fraction * box.size_x;
  const double hh = 0.5 * options_.central_fraction * box.size_y;
  const int u_begin = std::max(0, static_cast<int>(std::floor(box.center_x - hw)));
  const int u_end = std::min(depth_m.cols, static_cast<int>(std::ceil(box.center_x + hw)));
  const int v_begin = std::max(0, static_cast<int>(std::floor(box.center_y - hh)));
  const int v_end = std::min(depth_m.rows, static_cast<int>(std::ceil(box.center_y + hh)));
  std::vector<float> depths;
  for (int v = v_begin; v < v_end; ++v) {
    const float* row = depth_m.ptr<float>(v);
    for (int u = u_begin; u < u_end; ++u) {
      if (Usable(row[u])) depths.push_back(row[u]);
    }
  }
  // Peel depth clusters front to back: the nearest dominant one is the object unless its depth gives
  // the box an implausible metric size (an occluder), then the next one behind it is tried.
  for (int attempt = 0; attempt < options_.max_clusters; ++attempt) {
    if (static_cast<int>(depths.size()) < options_.min_valid_pixels) return std::nullopt;
    const internal::DepthInterval object = internal::NearestDominantCluster(depths, options_.cluster);
    std::vector<float> inliers, behind;
    for (float z : depths) {
      if (object.Contains(z)) {
        inliers.push_back(z);
      } else if (z >= object.far) {
        behind.push_back(z);
      }
    }
    if (static_cast<int>(inliers.size()) >= options_.min_valid_pixels) {
      auto middle = inliers.begin() + static_cast<std::ptrdiff_t>(inliers.size() / 2);
      std::nth_element(inliers.begin(), middle, inliers.end());
      if (!plausible || plausible(*middle)) return *middle;
    }
    depths = std::move(behind);
  }
  return std::nullopt;
}

std::optional<ObjectObservation> DepthLookupProjector::Project(const msg::Detection2D& detection,
                                                              const msg::DepthImage& depth,
                                                              const CameraView& view) const {
  const auto plausible = [&](double candidate) {
    return SizeImplausibility(detection.class_name, detection.bbox, candidate, view.camera,
                              options_.size_plausibility) <= options_.size_plausibility.max_chi2;
  };
  const std::optional<double> z = LookupDepth(detection.bbox, depth.depth_m, plausible);
  if (!z) return std::nullopt;
  const Eigen::Vector2d pixel(detection.bbox.center_x, detection.bbox.center_y);
  const Eigen::Vector3d p_camera = view.camera.BackProject(pixel, *z);  // seed 003 eq. 11
  const Pose3 T_world_camera = view.T_world_camera();                  // seed 000 eq. 8-9
  const double sigma_z = options_.depth_sigma_base + options_.depth_sigma_quadratic * (*z) * (*z);
  Eigen::Matrix3d covariance_camera =
      BackProjectionCovariance(view.camera.intrinsics(), pixel, *z, options_.pixel_sigma, sigma_z);
  covariance_camera += options_.model_sigma * options_.model_sigma * Eigen::Matrix3d::Identity();
  ObjectObservation observation;
  observation.class_name = detection.class_name;
  observation.class_id = detection.class_id;
  observation.score = detection.score;
  observation.position = T_world_camera * p_camera;
  observation.covariance = CovarianceToWorld(T_world_camera, covariance_camera);
  const double lateral_width = detection.bbox.size_x * (*z) / view.camera.intrinsics().fx;
  // The box's width as measured even when cut by the image's side (CutBySides): the depth at a cut
  // box's centre pixel lies off the object's centre column, and treating the width as a lower bound
  // moved RGB-D estimates too far (object_map_benchmark seeds 1-10: 25 -> 36 false positives).
  ShiftSurfaceToCentre(observation, T_world_camera.translation(), lateral_width, 0.0, options_.centre_shift);
  return observation;
}

}  // namespace semnav::projection
