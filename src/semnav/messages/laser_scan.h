#pragma once

// sensor_msgs/LaserScan: angles in radians in the laser frame (REP-103: 0 = forward, positive =
// counter-clockwise), ranges in metres. A reading outside [range_min, range_max) or non-finite is
// invalid; a reading equal to range_max is "no return".

#include <cmath>
#include <vector>

#include "semnav/messages/header.h"

namespace semnav::msg {

struct LaserScan {
  Header header;
  float angle_min = 0.0f;
  float angle_max = 0.0f;
  float angle_increment = 0.0f;
  float time_increment = 0.0f;
  float scan_time = 0.0f;
  float range_min = 0.0f;
  float range_max = 0.0f;
  std::vector<float> ranges;
  std::vector<float> intensities;

  double BeamAngle(std::size_t i) const { return angle_min + static_cast<double>(i) * angle_increment; }
  // A usable obstacle reading: finite and within [range_min, range_max).
  bool IsHit(std::size_t i) const {
    const float r = ranges[i];
    return std::isfinite(r) && r >= range_min && r < range_max;
  }
};

}  // namespace semnav::msg
