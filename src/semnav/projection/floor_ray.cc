#include "semnav/projection/floor_ray.h"

#include <cmath>

#include "semnav/core/error.h"

namespace semnav::projection {

std::string FloorRayOptions::Validate() const {
  if (!(bottom_fraction > 0.0 && bottom_fraction <= 1.0)) return "bottom_fraction: must be in (0, 1]";
  if (!(side_margin_px >= 0.0 && bottom_margin_px >= 0.0)) return "side_margin_px/bottom_margin_px: must be >= 0";
  if (!(reference_width_px >= 0.0)) return "reference_width_px: must be >= 0";
  if (!(min_ray_down > 0.0 && min_ray_down < 1.0)) return "min_ray_down: must be in (0, 1)";
  if (!(max_range > 0.0)) return "max_range: must be > 0";
  if (!(pixel_sigma_u >= 0.0 && pixel_sigma_v >= 0.0 && relative_sigma_v >= 0.0 && height_sigma >= 0.0 &&
        model_sigma >= 0.0 && contact_error_fraction_v >= 0.0)) {
    return "pixel_sigma_u/pixel_sigma_v/relative_sigma_v/height_sigma/model_sigma/contact_error_fraction_v: must be >= 0";
  }
  if (!std::isfinite(floor_z)) return "floor_z: must be finite";
  return {};
}

void ApplyPlottingRules(PlottingRules rules, FloorRayOptions& options) {
  const FloorRayOptions seed002;
  const bool semnav = rules == PlottingRules::kSemnav;
  options.bottom_fraction = semnav ? 1.0 : seed002.bottom_fraction;
  options.side_margin_px = semnav ? 20.0 : seed002.side_margin_px;
  options.bottom_margin_px = semnav ? 4.0 : seed002.bottom_margin_px;
  options.max_range = semnav ? 6.0 : seed002.max_range;
  options.relative_sigma_v = semnav ? 0.05 : seed002.relative_sigma_v;
  options.contact_error_fraction_v = semnav ? 0.3 : seed002.contact_error_fraction_v;
  options.size_check.enabled = semnav;
}

FloorRayProjector::FloorRayProjector(const FloorRayOptions& options) : options_(options) {
  const std::string problem = options_.Validate();
  SEMNAV_CHECK(problem.empty(), "FloorRayOptions: " + problem);
}

double FloorRayProjector::PixelScale(int width) const {
  return options_.reference_width_px > 0.0 ? width / options_.reference_width_px : 1.0;
}

bool FloorRayProjector::PassesPlottingRules(const Eigen::Vector2d& pixel, int width, int height) const {
  const double scale = PixelScale(width);
  if (pixel.y() < (1.0 - options_.bottom_fraction) * height) return false;
  if (options_.bottom_margin_px > 0.0 && pixel.y() > height - scale * options_.bottom_margin_px) return false;
  const double margin = scale * options_.side_margin_px;
  return pixel.x() >= margin && pixel.x() <= width - margin;
}

std::optional<Eigen::Vector3d> FloorRayProjector::IntersectFloor(const Eigen::Vector2d& pixel,
                                                                const PinholeCamera& camera,
                                                                const Pose3& T_world_camera) const {
  // Eq. 3 and the map <- camera rotation: the unit ray in the optical frame straight to the map.
  const Eigen::Vector3d r_map = T_world_camera.rotation() * camera.PixelRay(pixel);
  const Eigen::Vector3d& p_cam = T_world_camera.translation();
  if (r_map.z() > -options_.min_ray_down) return std::nullopt;  // parallel to the floor or upwards
  const double lambda = -(p_cam.z() - options_.floor_z) / r_map.z();  // eq. 6
  if (!(lambda > 0.0)) return std::nullopt;                          // behind the camera
  return Eigen::Vector3d(p_cam + lambda * r_map);                    // eq. 4
}

std::optional<ObjectObservation> FloorRayProjector::Project(const msg::Detection2D& detection,
                                                           const CameraView& view) const {
  const Eigen::Vector2d pixel(detection.bbox.center_x, detection.bbox.center_y + 0.5 * detection.bbox.size_y);  // eq. 1-2
  if (!PassesPlottingRules(pixel, view.camera.width(), view.camera.height())) return std::nullopt;
  const Pose3 T_world_camera = view.T_world_camera();
  const std::optional<Eigen::Vector3d> point = IntersectFloor(pixel, view.camera, T_world_camera);
  if (!point) return std::nullopt;
  if ((point->head<2>() - T_world_camera.translation().head<2>()).norm() > options_.max_range) return std::nullopt;
  const double range = (T_world_camera.inverse() * *point).z();  // along the optical axis
  if (SizeImplausibility(detection.class_name, detection.bbox, range, view.camera, options_.size_check) >
      options_.size_check.max_chi2) {
    return std::nullopt;
  }

  // Covariance: numerical Jacobian of the floor point w.r.t. (u, v, camera height). A perturbed ray
  // that no longer meets the floor means the point is extremely unstable: reject it.
  Eigen::Matrix<double, 3, 3> J;
  const double h = 0.5;  // px
  for (int k = 0; k < 2; ++k) {
    Eigen::Vector2d plus = pixel, minus = pixel;
    plus[k] += h;
    minus[k] -= h;
    const auto a = IntersectFloor(plus, view.camera, T_world_camera);
    const auto b = IntersectFloor(minus, view.camera, T_world_camera);
    if (!a || !b) return std::nullopt;
    J.col(k) = (*a - *b) / (2.0 * h);
  }
  // Raising the camera by dz moves the point along the ray's floor direction by dz / tan(depression).
  const Eigen::Vector3d horizontal(point->x() - T_world_camera.translation().x(),
                                   point->y() - T_world_camera.translation().y(), 0.0);
  const double height = T_world_camera.translation().z() - options_.floor_z;
  J.col(2) = height > 0.0 ? Eigen::Vector3d(horizontal / height) : Eigen::Vector3d::Zero();
  const double scale = PixelScale(view.camera.width());
  const double sigma_u = scale * options_.pixel_sigma_u;
  const double sigma_v = scale * options_.pixel_sigma_v + options_.relative_sigma_v * detection.bbox.size_y;
  const Eigen::Vector3d variances(sigma_u * sigma_u, sigma_v * sigma_v,
                                  options_.height_sigma * options_.height_sigma);
  ObjectObservation observation;
  observation.class_name = detection.class_name;
  observation.class_id = detection.class_id;
  observation.score = detection.score;
  observation.position = *point;
  observation.covariance = J * variances.asDiagonal() * J.transpose() +
                           options_.model_sigma * options_.model_sigma * Eigen::Matrix3d::Identity();
  if (options_.contact_error_fraction_v > 0.0) {
    const double sigma_gross = options_.contact_error_fraction_v * detection.bbox.size_y;
    observation.gross_covariance = observation.covariance + sigma_gross * sigma_gross * J.col(1) * J.col(1).transpose();
  }
  if (options_.centre_shift.enabled) {
    const double lateral_width = detection.bbox.size_x * range / view.camera.intrinsics().fx;
    ShiftSurfaceToCentre(observation, T_world_camera.translation(), lateral_width, 0.0, options_.centre_shift,
                         CutBySides(detection.bbox, view.camera.width(), options_.centre_shift));
    observation.position.z() = options_.floor_z + 0.5 * DefaultClassSize(detection.class_name).z();
  }
  return observation;
}

}  // namespace semnav::projection
