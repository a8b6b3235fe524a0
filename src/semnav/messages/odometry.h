#pragma once

// nav_msgs/Odometry (planar subset) and raw wheel encoder ticks.

#include <array>
#include <cstdint>
#include <string>

#include "semnav/core/pose2.h"
#include "semnav/messages/header.h"

namespace semnav::msg {

struct Twist2 {
  double linear_x = 0.0;   // m/s along base_link x
  double angular_z = 0.0;  // rad/s about base_link z
};

struct Odometry {
  Header header;                              // frame_id: "odom"
  std::string child_frame_id = kBaseLinkFrame;
  Pose2 pose;                                 // T_odom_base_link
  std::array<double, 9> pose_covariance{};    // row-major (x, y, yaw)
  Twist2 twist;
};

// Cumulative encoder counts of the two drive wheels (seed 000 eq. 1-4 consume their increments).
struct WheelTicks {
  Header header;
  std::int64_t left = 0;
  std::int64_t right = 0;
};

}  // namespace semnav::msg
