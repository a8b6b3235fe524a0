#pragma once

// Writes CARMEN logs that CarmenReader (and other CARMEN tools: GMapping, the Freiburg benchmark
// evaluator) read: FLASER + ODOM + PARAM, ROBOTLASER1 for scans of any geometry, and semnav's
// SEMNAV_TICKS line for raw wheel encoder counts (format in carmen_log.h). The log is built in memory
// and written by Close() atomically (temporary file + rename); a path ending in ".gz" is gzip-compressed.
//
// Number formats: ranges in the shortest text that reads back to the same float (1.07, 81.83); poses
// with 6 decimals (metres, radians); timestamps in seconds with 6 decimals (microseconds, the
// precision of CARMEN's ipc timestamps). The logger_timestamp is written equal to the ipc timestamp.

#include <filesystem>
#include <optional>
#include <string>

#include "semnav/core/error.h"
#include "semnav/core/pose2.h"
#include "semnav/messages/laser_scan.h"
#include "semnav/messages/odometry.h"

namespace semnav::io {

class CarmenWriter {
 public:
  explicit CarmenWriter(std::filesystem::path path, std::string hostname = "semnav");

  // "# text" (text must be one line).
  void WriteComment(const std::string& text);
  // "PARAM name value hostname timestamp" (the layout of the rebuilt benchmark logs).
  void WriteParam(const std::string& name, const std::string& value, const Time& stamp);
  // ODOM from pose (x, y, theta), twist (tv, rv) and header.stamp.
  void WriteOdometry(const msg::Odometry& odometry, double accel = 0.0);
  // FLASER: the scan must have the reader's FLASER geometry (angle_min -pi/2, angle_max +pi/2,
  // evenly spaced; see carmen_log.h) and the same range_max as earlier FLASER scans, because the
  // line stores neither. Before the first FLASER line a PARAM robot_front_laser_max <range_max> is
  // written, so the reader recovers range_max exactly. Readings of +inf (the ROS "no return") are
  // written as range_max. Returns kInvalidArgument (nothing written) when the geometry differs.
  Status WriteFlaser(const msg::LaserScan& scan, const Pose2& odom_pose, const Pose2& laser_pose);
  // ROBOTLASER1: stores start angle, resolution and maximum range, so any geometry round-trips.
  void WriteRobotLaser(const msg::LaserScan& scan, const Pose2& odom_pose, const Pose2& laser_pose);
  // SEMNAV_TICKS left right ipc_timestamp hostname logger_timestamp.
  void WriteTicks(const msg::WheelTicks& ticks);

  // The text so far (tests).
  const std::string& text() const { return text_; }
  // Writes the file atomically (gzip when the path ends in ".gz").
  Status Close();

 private:
  void AppendTail(const Time& stamp);
  void AppendRanges(const msg::LaserScan& scan);

  std::filesystem::path path_;
  std::string hostname_;
  std::string text_;
  std::optional<float> flaser_range_max_;
};

// gzip-compresses `data` (RFC 1952 stream, zlib default level).
Result<std::string> GzipCompress(std::string_view data);

}  // namespace semnav::io
