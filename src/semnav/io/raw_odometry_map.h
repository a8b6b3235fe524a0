#pragma once

// The first real map (`semnav scan-to-grid`): every scan of a log ray-cast into a log-odds grid at its
// RAW odometry pose, T_odom_laser = T_odom_base_link * T_base_link_laser, with no correction. Odometry
// drift smears it (Intel's rotational drift badly); it is the baseline that SLAM must beat. Plus a
// PNG preview for people.

#include <Eigen/Core>
#include <functional>
#include <vector>

#include <opencv2/core.hpp>

#include "semnav/grid/occupancy_grid.h"
#include "semnav/grid/scan_insertion.h"
#include "semnav/io/carmen_log.h"

namespace semnav::io {

struct RawOdometryMapOptions {
  grid::OccupancyGridOptions grid;           // resolution etc.
  grid::ScanInsertionOptions insertion;
  // T_base_link_laser: forward offset of the laser (CARMEN PARAM robot_frontlaser_offset).
  double laser_forward_offset = 0.0;
  // Called every `progress_every` scans with (scans done, total).
  std::function<void(std::size_t, std::size_t)> progress;
  std::size_t progress_every = 1000;
};

struct RawOdometryMap {
  grid::OccupancyGrid grid;
  std::vector<Eigen::Vector2d> trajectory;  // laser positions in the map (= odom) frame, scan order
  grid::ScanInsertionStats totals;
};

RawOdometryMap BuildRawOdometryMap(const std::vector<CarmenLaser>& scans, const RawOdometryMapOptions& options);

// A BGR preview: free white, occupied black, unknown grey (map_saver's 254/0/205), north (max y) up,
// the trajectory drawn in blue, scaled up by an integer factor so the short side is >= min_side px.
cv::Mat MapPreviewImage(const msg::OccupancyGrid& grid, const std::vector<Eigen::Vector2d>& trajectory,
                        int min_side = 600);

}  // namespace semnav::io
