#pragma once

// Beam endpoints of a scan in the laser frame (seed 000 eq. 5 without the robot pose): only real
// returns (LaserScan::IsHit: "no return" readings at the sensor maximum are dropped) up to max_range.

#include <Eigen/Core>
#include <cmath>
#include <vector>

#include "semnav/messages/laser_scan.h"

namespace semnav::slam {

inline std::vector<Eigen::Vector2d> ScanPoints(const msg::LaserScan& scan, double max_range) {
  std::vector<Eigen::Vector2d> points;
  points.reserve(scan.ranges.size());
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    if (!scan.IsHit(i) || scan.ranges[i] > max_range) continue;
    const double a = scan.BeamAngle(i);
    points.emplace_back(scan.ranges[i] * std::cos(a), scan.ranges[i] * std::sin(a));
  }
  return points;
}

// Keeps a point only if it is at least `min_spacing` from the previously kept one (scan order): a
// cheap voxel-like filter that evens out the dense near-range returns.
inline std::vector<Eigen::Vector2d> ThinPoints(const std::vector<Eigen::Vector2d>& points, double min_spacing) {
  std::vector<Eigen::Vector2d> kept;
  kept.reserve(points.size());
  for (const Eigen::Vector2d& p : points) {
    if (kept.empty() || (p - kept.back()).squaredNorm() >= min_spacing * min_spacing) kept.push_back(p);
  }
  return kept;
}

}  // namespace semnav::slam
