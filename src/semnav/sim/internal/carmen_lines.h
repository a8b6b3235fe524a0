#pragma once

// CARMEN log lines as the real logs in ../shared/datasets/laser have them (README there):
//   ODOM x y theta tv rv accel ipc_timestamp ipc_hostname logger_timestamp
//   FLASER n r_1 ... r_n x y theta odom_x odom_y odom_theta ipc_timestamp ipc_hostname logger_timestamp
//   TRUEPOS true_x true_y true_theta odom_x odom_y odom_theta ipc_timestamp ipc_hostname logger_timestamp
// (TRUEPOS is what CARMEN's own simulator logs), plus the raw encoder counts, which CARMEN has no
// message for:
//   WHEELTICKS left right ipc_timestamp ipc_hostname logger_timestamp
// Local formatting until the io module's CARMEN writer is used for it.

#include <cstdint>
#include <string>

#include "semnav/core/pose2.h"
#include "semnav/core/time.h"
#include "semnav/messages/laser_scan.h"

namespace semnav::sim::internal {

inline constexpr const char* kCarmenHost = "semnav-sim";

std::string CarmenParamLine(const std::string& name, const std::string& value);
std::string CarmenOdomLine(const Pose2& odom, double tv, double rv, Time stamp);
std::string CarmenLaserLine(const msg::LaserScan& scan, const Pose2& laser_pose, const Pose2& odom, Time stamp);
std::string CarmenTruePosLine(const Pose2& truth, const Pose2& odom, Time stamp);
std::string CarmenTicksLine(std::int64_t left, std::int64_t right, Time stamp);

}  // namespace semnav::sim::internal
