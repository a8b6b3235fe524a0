#include "semnav/io/log_info.h"

#include <fmt/format.h>

#include <algorithm>
#include <optional>

namespace semnav::io {
namespace {

// Running state of the figures that need the previous record of a kind.
struct Tracker {
  std::optional<Pose2> last_laser_pose;
  std::optional<Pose2> last_odom_pose;
  std::optional<Time> last_laser_time;
  std::optional<Time> last_odom_time;
};

void AddTime(const Time& stamp, LogInfo* info) {
  const double t = stamp.seconds();
  if (!info->has_time) {
    info->time_min = info->time_max = t;
    info->has_time = true;
  }
  info->time_min = std::min(info->time_min, t);
  info->time_max = std::max(info->time_max, t);
}

void AddLaser(const CarmenLaser& laser, Tracker* tracker, LogInfo* info) {
  ++info->scans;
  ++info->beams_per_scan[laser.scan.ranges.size()];
  for (float r : laser.scan.ranges) {
    if (r >= laser.scan.range_max) ++info->no_return_readings;
  }
  AddTime(laser.scan.header.stamp, info);
  if (tracker->last_laser_time && laser.scan.header.stamp < *tracker->last_laser_time) {
    ++info->laser_time_backward_steps;
  }
  tracker->last_laser_time = laser.scan.header.stamp;
  if (!laser.has_pose) return;
  if (tracker->last_laser_pose) {
    info->laser_odometry_path_m += (laser.odom_pose.translation() - tracker->last_laser_pose->translation()).norm();
  }
  tracker->last_laser_pose = laser.odom_pose;
}

void AddOdometry(const msg::Odometry& odom, Tracker* tracker, LogInfo* info) {
  AddTime(odom.header.stamp, info);
  if (tracker->last_odom_time && odom.header.stamp < *tracker->last_odom_time) ++info->odom_time_backward_steps;
  tracker->last_odom_time = odom.header.stamp;
  if (tracker->last_odom_pose) {
    info->odom_line_path_m += (odom.pose.translation() - tracker->last_odom_pose->translation()).norm();
  }
  tracker->last_odom_pose = odom.pose;
}

}  // namespace

std::vector<std::pair<std::string, std::int64_t>> LogInfo::SortedCounts() const {
  std::vector<std::pair<std::string, std::int64_t>> sorted(line_counts.begin(), line_counts.end());
  std::stable_sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  return sorted;
}

LogInfo ComputeLogInfo(const std::filesystem::path& path, const CarmenReaderOptions& options) {
  LogInfo info;
  info.path = path.string();
  CarmenReader reader(path, options);
  info.flaser_range_max = reader.flaser_range_max();
  Tracker tracker;
  CarmenRecord record;
  while (reader.Next(&record)) {
    switch (record.type) {
      case CarmenRecordType::kLaser: AddLaser(record.laser, &tracker, &info); break;
      case CarmenRecordType::kOdometry: AddOdometry(record.odometry, &tracker, &info); break;
      case CarmenRecordType::kWheelTicks: AddTime(record.ticks.header.stamp, &info); break;
      case CarmenRecordType::kParam: break;
    }
  }
  info.line_counts = reader.line_counts();
  info.comment_lines = reader.comment_lines();
  info.unknown_lines = reader.unknown_lines();
  return info;
}

std::string FormatLogInfo(const LogInfo& info) {
  std::string out = fmt::format("log: {}\n", info.path);
  std::string counts;
  for (const auto& [type, count] : info.SortedCounts()) {
    counts += fmt::format("{}{} {}", counts.empty() ? "" : ", ", type, count);
  }
  out += fmt::format("lines: {}\n", counts.empty() ? "none" : counts);
  out += fmt::format("comment lines: {}, lines of unparsed types: {}\n", info.comment_lines, info.unknown_lines);
  std::string beams;
  for (const auto& [n, scans] : info.beams_per_scan) {
    beams += fmt::format("{}{}", beams.empty() ? "" : ", ", n);
    if (info.beams_per_scan.size() > 1) beams += fmt::format(" ({} scans)", scans);
  }
  out += fmt::format("beams per scan: {}\n", beams.empty() ? "no scans" : beams);
  out += fmt::format("laser range max: {:.2f} m ({} no-return readings)\n", info.flaser_range_max,
                     info.no_return_readings);
  out += fmt::format("time span: {:.1f} s (max - min timestamp; {:.6f} .. {:.6f})\n", info.time_span(),
                     info.time_min, info.time_max);
  out += fmt::format("timestamps going backwards in file order: {} laser, {} ODOM\n",
                     info.laser_time_backward_steps, info.odom_time_backward_steps);
  out += fmt::format("odometry path: {:.0f} m (laser odometry poses)\n", info.laser_odometry_path_m);
  if (info.line_counts.contains("ODOM")) {
    out += fmt::format("ODOM-line path: {:.0f} m\n", info.odom_line_path_m);
  }
  return out;
}

}  // namespace semnav::io
