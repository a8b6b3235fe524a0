#pragma once

// A depth image as a virtual planar laser scan, so RGB-D-only datasets (TUM RGB-D) get an occupancy
// grid through the same beam model as the laser (seed 000 eq. 5, grid/scan_insertion.h), as seed
// 001 projects its 3D map to the floor plane. Depth pixels are back-projected to the world (seed 003
// eq. 11, seed 000 eq. 8-9); those between min_height and max_height above the floor are obstacles;
// per bearing (seen from the camera's floor position) the nearest one is the beam's range.

#include <string>

#include "semnav/core/pose2.h"
#include "semnav/messages/image.h"
#include "semnav/messages/laser_scan.h"
#include "semnav/projection/observation.h"

namespace semnav::projection {

struct DepthScanOptions {
  int stride = 4;              // px between sampled pixels
  double min_height = 0.10;    // m above the floor (z = 0): lower points are floor
  double max_height = 1.90;    // m: higher points are ceiling, lamps
  double angle_increment = 0.25 * 3.14159265358979323846 / 180.0;  // rad per virtual beam
  double max_range = 6.0;      // m
  std::string Validate() const;
};

struct DepthScan {
  msg::LaserScan scan;  // beams over [-pi, pi); range_max where nothing was seen
  Pose2 T_map_laser;    // the camera's floor position, heading 0 (bearings are map-frame angles)
};

DepthScan DepthToScan(const msg::DepthImage& depth, const CameraView& view, const DepthScanOptions& options);

}  // namespace semnav::projection
