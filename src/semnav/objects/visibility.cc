#include "semnav/objects/visibility.h"

#include <algorithm>
#include <cmath>

namespace semnav::objects {

std::string VisibilityOptions::Validate() const {
  if (!(min_range >= 0.0 && max_range > min_range)) return "min_range/max_range: need 0 <= min_range < max_range";
  if (!(full_quality_range > min_range && full_quality_range <= max_range)) {
    return "full_quality_range: must be in (min_range, max_range]";
  }
  if (!(image_margin_px >= 0.0 && side_margin_px >= 0.0)) return "image_margin_px/side_margin_px: must be >= 0";
  if (!(bottom_fraction > 0.0 && bottom_fraction <= 1.0)) return "bottom_fraction: must be in (0, 1]";
  if (!(reference_width_px >= 0.0)) return "reference_width_px: must be >= 0";
  if (!(occlusion_tolerance > 0.0)) return "occlusion_tolerance: must be > 0";
  if (!(min_visible_fraction >= 0.0 && full_visible_fraction > min_visible_fraction && full_visible_fraction <= 1.0)) {
    return "min_visible_fraction/full_visible_fraction: need 0 <= min < full <= 1";
  }
  if (!(min_height_fraction >= 0.0 && full_height_fraction > min_height_fraction)) {
    return "min_height_fraction/full_height_fraction: need 0 <= min < full";
  }
  if (!(truncation_exponent >= 0.0 && min_quality >= 0.0 && min_quality < 1.0)) {
    return "truncation_exponent/min_quality: need exponent >= 0 and quality in [0, 1)";
  }
  if (occupied_threshold < 1 || occupied_threshold > 100) return "occupied_threshold: must be in [1, 100]";
  if (!(object_clearance >= 0.0)) return "object_clearance: must be >= 0";
  return {};
}

bool GridLineBlocked(const msg::OccupancyGrid& grid, const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                     double clearance, int occupied_threshold) {
  const double length = (to - from).norm() - clearance;
  if (length <= 0.0) return false;
  const Eigen::Vector2d direction = (to - from).normalized();
  // Sample at half-cell steps in the grid's frame (map_server origins may carry a yaw).
  const Pose3 T_grid_map = grid.info.origin.inverse();
  const double step = 0.5 * grid.info.resolution;
  for (double s = 0.0; s <= length; s += step) {
    const Eigen::Vector2d p = from + s * direction;
    const Eigen::Vector3d q = T_grid_map * Eigen::Vector3d(p.x(), p.y(), 0.0);
    const long cx = static_cast<long>(std::floor(q.x() / grid.info.resolution));
    const long cy = static_cast<long>(std::floor(q.y() / grid.info.resolution));
    if (cx < 0 || cy < 0 || cx >= static_cast<long>(grid.info.width) || cy >= static_cast<long>(grid.info.height)) {
      continue;
    }
    if (grid.at(static_cast<std::uint32_t>(cx), static_cast<std::uint32_t>(cy)) >= occupied_threshold) return true;
  }
  return false;
}

namespace {

double Ramp(double x, double lo, double hi) { return std::clamp((x - lo) / (hi - lo), 0.0, 1.0); }

// Truncation and occlusion factors from a grid of samples on the object's silhouette (the vertical
// plane through its centre, perpendicular to the horizontal viewing direction).
double SilhouetteFactor(const Eigen::Vector3d& centre, const Eigen::Vector3d& size, const projection::CameraView& view,
                        const Pose3& T_camera_world, const msg::DepthImage* depth, const VisibilityOptions& options) {
  const Eigen::Vector3d camera = view.T_world_camera().translation();
  Eigen::Vector2d along = (centre - camera).head<2>();
  along = along.norm() > 1e-9 ? along.normalized() : Eigen::Vector2d(1.0, 0.0);
  const Eigen::Vector3d across(-along.y(), along.x(), 0.0);
  const double width = 0.5 * (size.x() + size.y());
  const double own_depth = 0.5 * std::max(size.x(), size.y());
  const bool use_depth = depth != nullptr && !depth->depth_m.empty();
  constexpr int kColumns = 4, kRows = 3;
  int inside = 0, measured = 0, unoccluded = 0;
  for (int i = 0; i < kColumns; ++i) {
    for (int j = 0; j < kRows; ++j) {
      const double s = (i + 0.5) / kColumns - 0.5;
      const double t = (j + 0.5) / kRows - 0.5;
      const Eigen::Vector3d p_camera = T_camera_world * (centre + s * width * across + Eigen::Vector3d(0, 0, t * size.z()));
      const auto pixel = view.camera.Project(p_camera);
      if (!pixel || !view.camera.IsInImage(*pixel, 0.0)) continue;
      ++inside;
      if (!use_depth) continue;
      const int u = std::clamp(static_cast<int>(pixel->x()), 0, depth->depth_m.cols - 1);
      const int v = std::clamp(static_cast<int>(pixel->y()), 0, depth->depth_m.rows - 1);
      const float z = depth->depth_m.at<float>(v, u);
      if (!std::isfinite(z) || z <= 0.0f) continue;
      ++measured;
      if (z >= p_camera.z() - own_depth - options.occlusion_tolerance) ++unoccluded;
    }
  }
  const double truncation = std::pow(static_cast<double>(inside) / (kColumns * kRows), options.truncation_exponent);
  if (!use_depth) return truncation;
  if (measured == 0) return 0.0;  // cannot tell
  return truncation * Ramp(static_cast<double>(unoccluded) / measured, options.min_visible_fraction,
                           options.full_visible_fraction);
}

}  // namespace

double ExpectedDetectionQuality(const Eigen::Vector3d& object_position, const Eigen::Vector3d& size,
                                const projection::CameraView& view, const msg::DepthImage* depth,
                                const msg::OccupancyGrid* grid, const VisibilityOptions& options) {
  const Pose3 T_world_camera = view.T_world_camera();
  const Pose3 T_camera_world = T_world_camera.inverse();
  const Eigen::Vector3d reference =
      options.use_floor_point ? Eigen::Vector3d(object_position.x(), object_position.y(), 0.0) : object_position;
  const double range = (object_position - T_world_camera.translation()).head<2>().norm();
  if (range < options.min_range || range > options.max_range) return 0.0;
  const auto pixel = view.camera.Project(T_camera_world * reference);
  const double scale = options.reference_width_px > 0.0 ? view.camera.width() / options.reference_width_px : 1.0;
  if (!pixel || !view.camera.IsInImage(*pixel, scale * options.image_margin_px)) return 0.0;
  if (pixel->y() < (1.0 - options.bottom_fraction) * view.camera.height()) return 0.0;
  const double side = scale * options.side_margin_px;
  if (pixel->x() < side || pixel->x() > view.camera.width() - side) return 0.0;
  const double z = (T_camera_world * object_position).z();
  if (!(z > 0.0)) return 0.0;
  // Apparent size: the larger of the object's height and its mean footprint side (a laptop or a
  // book is wide, not tall), in image heights.
  const double extent = std::max(size.z(), 0.5 * (size.x() + size.y()));
  const double height_fraction = view.camera.intrinsics().fy * extent / z / view.camera.height();
  double quality = Ramp(height_fraction, options.min_height_fraction, options.full_height_fraction);
  // Detection probability also falls with range beyond what the apparent size explains (depth noise,
  // blur, fewer pixels per feature): linearly from full_quality_range to zero at max_range.
  quality *= 1.0 - Ramp(range, options.full_quality_range, options.max_range);
  if (quality < options.min_quality) return 0.0;
  quality *= SilhouetteFactor(object_position, size, view, T_camera_world, depth, options);
  if (quality < options.min_quality) return 0.0;
  if (grid != nullptr && grid->info.width > 0 &&
      GridLineBlocked(*grid, T_world_camera.translation().head<2>(), object_position.head<2>(),
                      options.object_clearance, options.occupied_threshold)) {
    return 0.0;
  }
  return quality;
}

}  // namespace semnav::objects
