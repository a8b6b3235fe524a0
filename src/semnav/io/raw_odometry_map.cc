#include "semnav/io/raw_odometry_map.h"

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "semnav/io/map_server.h"

namespace semnav::io {

RawOdometryMap BuildRawOdometryMap(const std::vector<CarmenLaser>& scans, const RawOdometryMapOptions& options) {
  RawOdometryMap map{grid::OccupancyGrid(options.grid), {}, {}};
  map.trajectory.reserve(scans.size());
  const Pose2 T_base_link_laser(options.laser_forward_offset, 0.0, 0.0);
  for (std::size_t i = 0; i < scans.size(); ++i) {
    // Raw odometry is the map: T_map_laser = T_odom_base_link * T_base_link_laser.
    const Pose2 T_map_laser = scans[i].odom_pose * T_base_link_laser;
    const grid::ScanInsertionStats stats = grid::InsertScan(scans[i].scan, T_map_laser, options.insertion, &map.grid);
    map.totals.hits += stats.hits;
    map.totals.cleared += stats.cleared;
    map.totals.skipped += stats.skipped;
    map.trajectory.push_back(T_map_laser.translation());
    if (options.progress && ((i + 1) % options.progress_every == 0 || i + 1 == scans.size())) {
      options.progress(i + 1, scans.size());
    }
  }
  return map;
}

cv::Mat MapPreviewImage(const msg::OccupancyGrid& grid, const std::vector<Eigen::Vector2d>& trajectory, int min_side) {
  const cv::Mat grey = MapSaverImage(grid);  // row 0 = top = max y
  if (grey.empty()) return cv::Mat();
  const int scale = std::max(1, (min_side + std::min(grey.cols, grey.rows) - 1) / std::min(grey.cols, grey.rows));
  cv::Mat preview;
  cv::resize(grey, preview, cv::Size(grey.cols * scale, grey.rows * scale), 0, 0, cv::INTER_NEAREST);
  cv::cvtColor(preview, preview, cv::COLOR_GRAY2BGR);
  // World -> preview pixel; the grid is axis-aligned (scan-to-grid grids have no origin yaw).
  const Eigen::Vector3d& origin = grid.info.origin.translation();
  const double pixels_per_metre = scale / static_cast<double>(grid.info.resolution);
  std::vector<cv::Point> points;
  points.reserve(trajectory.size());
  for (const Eigen::Vector2d& p : trajectory) {
    const double u = (p.x() - origin.x()) * pixels_per_metre;
    const double v = preview.rows - (p.y() - origin.y()) * pixels_per_metre;
    points.emplace_back(static_cast<int>(u), static_cast<int>(v));
  }
  if (points.size() >= 2) {
    cv::polylines(preview, points, /*isClosed=*/false, cv::Scalar(200, 80, 0), std::max(1, scale / 2), cv::LINE_AA);
  }
  return preview;
}

}  // namespace semnav::io
