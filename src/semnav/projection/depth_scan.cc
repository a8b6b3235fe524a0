#include "semnav/projection/depth_scan.h"

#include <cmath>

namespace semnav::projection {

std::string DepthScanOptions::Validate() const {
  if (stride < 1) return "stride: must be >= 1";
  if (!(max_height > min_height)) return "min_height/max_height: need min_height < max_height";
  if (!(angle_increment > 0.0 && max_range > 0.0)) return "angle_increment/max_range: must be > 0";
  return {};
}

DepthScan DepthToScan(const msg::DepthImage& depth, const CameraView& view, const DepthScanOptions& options) {
  const Pose3 T_world_camera = view.T_world_camera();
  const Eigen::Vector3d camera = T_world_camera.translation();
  DepthScan out;
  out.T_map_laser = Pose2(camera.x(), camera.y(), 0.0);
  msg::LaserScan& scan = out.scan;
  const int beams = static_cast<int>(std::ceil(2.0 * M_PI / options.angle_increment));
  scan.angle_min = static_cast<float>(-M_PI);
  scan.angle_increment = static_cast<float>(options.angle_increment);
  scan.angle_max = static_cast<float>(-M_PI + (beams - 1) * options.angle_increment);
  scan.range_min = 0.05f;
  scan.range_max = static_cast<float>(options.max_range);
  // Beams that saw nothing stay at range_max ("no return"); InsertScan then never marks them, and
  // clears free space only up to its own limit. Only bearings that saw something get a reading.
  scan.ranges.assign(static_cast<std::size_t>(beams), std::numeric_limits<float>::quiet_NaN());
  for (int v = 0; v < depth.depth_m.rows; v += options.stride) {
    const float* row = depth.depth_m.ptr<float>(v);
    for (int u = 0; u < depth.depth_m.cols; u += options.stride) {
      const float z = row[u];
      if (!std::isfinite(z) || z <= 0.0f) continue;
      const Eigen::Vector3d p = T_world_camera * view.camera.BackProject(Eigen::Vector2d(u, v), z);
      if (p.z() < options.min_height || p.z() > options.max_height) continue;
      const Eigen::Vector2d d = (p - camera).head<2>();
      const double range = d.norm();
      if (range > options.max_range || range < scan.range_min) continue;
      const int beam = static_cast<int>(std::floor((std::atan2(d.y(), d.x()) + M_PI) / options.angle_increment));
      if (beam < 0 || beam >= beams) continue;
      float& r = scan.ranges[static_cast<std::size_t>(beam)];
      if (!(r <= range)) r = static_cast<float>(range);
    }
  }
  return out;
}

}  // namespace semnav::projection
