#pragma once

// TUM RGB-D benchmark trajectory files: one pose per line, `timestamp tx ty tz qx qy qz qw`
// (seconds, metres, unit quaternion of T_world_body), '#' comments.

#include <filesystem>
#include <vector>

#include "semnav/core/error.h"
#include "semnav/core/pose3.h"
#include "semnav/core/time.h"

namespace semnav::io {

struct StampedPose3 {
  Time stamp;
  Pose3 pose;
};

// Formats (microsecond timestamps, metres to 1e-6, quaternion to 1e-9).
std::string FormatTumTrajectory(const std::vector<StampedPose3>& poses);
// Writes atomically.
Status WriteTumTrajectory(const std::filesystem::path& path, const std::vector<StampedPose3>& poses);
// Parses; errors name the file and line. Keeps file order.
Result<std::vector<StampedPose3>> ReadTumTrajectory(const std::filesystem::path& path);

}  // namespace semnav::io
