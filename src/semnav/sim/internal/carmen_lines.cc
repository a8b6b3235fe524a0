#include "semnav/sim/internal/carmen_lines.h"

#include <fmt/format.h>

namespace semnav::sim::internal {
namespace {
std::string Tail(Time stamp) { return fmt::format("{:.6f} {} {:.6f}\n", stamp.seconds(), kCarmenHost, stamp.seconds()); }
std::string PoseText(const Pose2& p) { return fmt::format("{:.6f} {:.6f} {:.6f}", p.x(), p.y(), p.theta()); }
}  // namespace

std::string CarmenParamLine(const std::string& name, const std::string& value) {
  return fmt::format("PARAM {} {} {} 0.000000\n", name, value, kCarmenHost);
}

std::string CarmenOdomLine(const Pose2& odom, double tv, double rv, Time stamp) {
  return fmt::format("ODOM {} {:.6f} {:.6f} 0.000000 {}", PoseText(odom), tv, rv, Tail(stamp));
}

std::string CarmenLaserLine(const msg::LaserScan& scan, const Pose2& laser_pose, const Pose2& odom, Time stamp) {
  std::string line = fmt::format("FLASER {}", scan.ranges.size());
  line.reserve(line.size() + scan.ranges.size() * 7 + 128);
  for (float r : scan.ranges) fmt::format_to(std::back_inserter(line), " {:.3f}", r);
  fmt::format_to(std::back_inserter(line), " {} {} {}", PoseText(laser_pose), PoseText(odom), Tail(stamp));
  return line;
}

std::string CarmenTruePosLine(const Pose2& truth, const Pose2& odom, Time stamp) {
  return fmt::format("TRUEPOS {} {} {}", PoseText(truth), PoseText(odom), Tail(stamp));
}

std::string CarmenTicksLine(std::int64_t left, std::int64_t right, Time stamp) {
  return fmt::format("WHEELTICKS {} {} {}", left, right, Tail(stamp));
}

}  // namespace semnav::sim::internal
