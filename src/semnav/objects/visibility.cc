#include "semnav/objects/visibility.h"

#include <cmath>

namespace semnav::objects {

std::string VisibilityOptions::Validate() const {
  if (!(min_range >= 0.0 && max_range > min_range)) return "min_range/max_range: need 0 <= min_range < max_range";
  if (!(image_margin_px >= 0.0 && side_margin_px >= 0.0)) return "image_margin_px/side_margin_px: must be >= 0";
  if (!(bottom_fraction > 0.0 && bottom_fraction <= 1.0)) return "bottom_fraction: must be in (0, 1]";
  if (!(occlusion_tolerance > 0.0)) return "occlusion_tolerance: must be > 0";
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

bool ExpectedVisible(const Eigen::Vector3d& object_position, const projection::CameraView& view,
                     const msg::DepthImage* depth, const msg::OccupancyGrid* grid, const VisibilityOptions& options) {
  const Pose3 T_world_camera = view.T_world_camera();
  const Eigen::Vector3d reference =
      options.use_floor_point ? Eigen::Vector3d(object_position.x(), object_position.y(), 0.0) : object_position;
  const Eigen::Vector3d p_camera = T_world_camera.inverse() * reference;
  const double range = (object_position - T_world_camera.translation()).head<2>().norm();
  if (range < options.min_range || range > options.max_range) return false;
  const auto pixel = view.camera.Project(p_camera);
  if (!pixel || !view.camera.IsInImage(*pixel, options.image_margin_px)) return false;
  if (pixel->y() < (1.0 - options.bottom_fraction) * view.camera.height()) return false;
  if (pixel->x() < options.side_margin_px || pixel->x() > view.camera.width() - options.side_margin_px) return false;
  if (depth != nullptr && !depth->depth_m.empty()) {
    const auto centre = view.camera.Project(T_world_camera.inverse() * object_position);
    if (!centre) return false;
    const int u = static_cast<int>(std::lround(centre->x()));
    const int v = static_cast<int>(std::lround(centre->y()));
    if (u < 0 || v < 0 || u >= depth->depth_m.cols || v >= depth->depth_m.rows) return false;
    const float measured = depth->depth_m.at<float>(v, u);
    if (!std::isfinite(measured) || measured <= 0.0f) return false;
    const double expected = (T_world_camera.inverse() * object_position).z();
    if (measured < expected - options.occlusion_tolerance) return false;
  }
  if (grid != nullptr && grid->info.width > 0 &&
      GridLineBlocked(*grid, T_world_camera.translation().head<2>(), object_position.head<2>(),
                      options.object_clearance, options.occupied_threshold)) {
    return false;
  }
  return true;
}

}  // namespace semnav::objects
