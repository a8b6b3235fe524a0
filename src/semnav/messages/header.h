#pragma once

#include <string>

#include "semnav/core/time.h"

namespace semnav::msg {

// std_msgs/Header.
struct Header {
  Time stamp;
  std::string frame_id;
};

// REP-105 frame names used throughout semnav.
inline constexpr const char* kMapFrame = "map";
inline constexpr const char* kOdomFrame = "odom";
inline constexpr const char* kBaseLinkFrame = "base_link";
inline constexpr const char* kLaserFrame = "laser";
inline constexpr const char* kCameraOpticalFrame = "camera_optical";

}  // namespace semnav::msg
