#pragma once

// Streaming reader of CARMEN logs (.clf / .log, plain or .gz), the format of the Freiburg SLAM
// benchmark logs in ../shared/datasets/laser and of the logs semnav's simulator writes.
//
// Lines are returned in FILE ORDER, never sorted: the ipc timestamps of the Intel log go backwards
// 631 times among FLASER lines (602 among ODOM lines) and the benchmark relations refer to them as
// they are.
//
// Line types read (tokens separated by blanks; `#` starts a comment line):
//   PARAM name value [ipc_timestamp] [ipc_hostname logger_timestamp]
//   ODOM x y theta tv rv accel ipc_timestamp ipc_hostname logger_timestamp
//   FLASER n r_1..r_n x y theta odom_x odom_y odom_theta ipc_timestamp ipc_hostname logger_timestamp
//   ROBOTLASER1 laser_type start_angle fov angular_resolution max_range accuracy remission_mode
//       n r_1..r_n m e_1..e_m laser_x laser_y laser_theta robot_x robot_y robot_theta tv rv
//       forward_safety_dist side_safety_dist turn_axis ipc_timestamp ipc_hostname logger_timestamp
//   RAWLASER1..RAWLASER4 laser_type start_angle fov angular_resolution max_range accuracy
//       remission_mode n r_1..r_n m e_1..e_m ipc_timestamp ipc_hostname logger_timestamp
//   SEMNAV_TICKS left right ipc_timestamp ipc_hostname logger_timestamp
//       (semnav's own line type: cumulative encoder counts of the left and right drive wheels,
//       written by the simulator; CARMEN itself has no wheel-tick message)
// Any other line type (NEFF, SYNC, RLASER, ...) is counted and skipped, not an error.
//
// FLASER beam geometry (the format stores no angles; this is the reader's convention): n beams
// evenly spaced over 180 degrees from -90 (right) to +90 (left) degrees inclusive, i.e.
// angle_min = -pi/2, angle_max = +pi/2, angle_increment = pi / (n - 1). For n = 361 this is exactly
// the 0.5 degree SICK geometry; for n = 180 the step is 1.0056 degrees (GMapping instead uses 1 degree
// and skips 0; the two differ by less than half a degree at any beam).
//
// Range readings: a reading at the sensor maximum is "no return" and is KEPT in ranges; range_max is
// set to the sensor maximum so LaserScan::IsHit() is false for it. FLASER lines do not store that
// maximum, so it is, in order of preference: CarmenReaderOptions::flaser_range_max if > 0; PARAM
// robot_front_laser_max if the log has one; else the largest FLASER reading of the whole log
// (found in a quick first pass when the reader is opened: for the shared logs this is the no-return
// value 81.83 / 50.00 / 81.91 / 51.22 of intel / aces / mit-csail / mit-killian). ROBOTLASER1 and
// RAWLASER lines carry their maximum_range, which is used as is.
// Non-finite readings ("nan", "inf") are an error by default (allow_non_finite_ranges keeps them;
// IsHit() is false for them); negative readings are always an error.

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "semnav/core/pose2.h"
#include "semnav/core/time.h"
#include "semnav/messages/laser_scan.h"
#include "semnav/messages/odometry.h"

namespace semnav::io {

struct CarmenReaderOptions {
  // Sensor maximum of FLASER scans in metres; 0 = from the log (see the file comment).
  double flaser_range_max = 0.0;
  // LaserScan::range_min of every scan: readings below it are invalid (CARMEN writes 0.00 for "no
  // measurement").
  double range_min = 0.01;
  // Keep "nan"/"inf" readings (as NaN/inf, never hits) instead of rejecting the line.
  bool allow_non_finite_ranges = false;
};

enum class CarmenRecordType { kParam, kOdometry, kLaser, kWheelTicks };

struct CarmenParam {
  std::string name;
  std::string value;
};

// One laser line: FLASER, ROBOTLASER1 or RAWLASER1-4.
struct CarmenLaser {
  std::string tag;           // the line type, e.g. "FLASER"
  int line = 0;              // 1-based line in the log
  msg::LaserScan scan;       // header.stamp = ipc_timestamp, frame_id = "laser"
  bool has_pose = false;     // false for RAWLASER (no pose on the line)
  Pose2 odom_pose;           // T_odom_base_link: the raw odometry (FLASER second triple)
  Pose2 laser_pose;          // the "laser / estimated" pose (FLASER first triple)
};

struct CarmenRecord {
  CarmenRecordType type = CarmenRecordType::kParam;
  std::string_view tag;       // the line type; valid until the next Next()
  int line = 0;               // 1-based line in the log
  std::string hostname;       // ipc_hostname ("" when the line has none)
  double logger_timestamp = 0.0;
  // Exactly one of these is filled, by `type`.
  CarmenParam param;
  msg::Odometry odometry;     // ODOM: pose = (x, y, theta), twist = (tv, rv); stamp = ipc_timestamp
  double odometry_accel = 0.0;
  CarmenLaser laser;
  msg::WheelTicks ticks;      // SEMNAV_TICKS
};

class CarmenReader {
 public:
  // Opens `path` (plain or gzip). Throws SemnavError naming the file if it cannot be opened, or, during
  // the first pass that finds the FLASER range maximum, on a line that cannot be parsed.
  explicit CarmenReader(const std::filesystem::path& path, const CarmenReaderOptions& options = {});
  ~CarmenReader();
  CarmenReader(const CarmenReader&) = delete;
  CarmenReader& operator=(const CarmenReader&) = delete;

  // Reads up to the next known record; returns false at the end of the file. Comment, empty and
  // unknown lines are counted and skipped. Throws SemnavError "<file>:<line>: <field>: <problem>" on a
  // malformed line. `record`'s buffers are reused from call to call (cheap streaming).
  bool Next(CarmenRecord* record);

  // Lines seen so far per line type (known and unknown, comments excluded).
  const std::map<std::string, std::int64_t, std::less<>>& line_counts() const { return line_counts_; }
  std::int64_t comment_lines() const { return comment_lines_; }
  std::int64_t unknown_lines() const { return unknown_lines_; }
  // The FLASER sensor maximum in use (see the file comment), 0 if the log has no FLASER line.
  double flaser_range_max() const { return flaser_range_max_; }
  const std::string& path() const;

 private:
  void ParseLine(std::string_view tag, CarmenRecord* record);
  void FindFlaserRangeMax();

  struct Impl;
  std::unique_ptr<Impl> impl_;
  CarmenReaderOptions options_;
  double flaser_range_max_ = 0.0;
  std::map<std::string, std::int64_t, std::less<>> line_counts_;
  std::int64_t comment_lines_ = 0;
  std::int64_t unknown_lines_ = 0;
};

// Every scan that has an odometry pose (FLASER, ROBOTLASER1), in file order: the input of SLAM and
// scan-to-grid. Throws SemnavError like CarmenReader. If `params` is given it receives the log's PARAM
// lines (name -> value; a later line wins).
std::vector<CarmenLaser> LoadScans(const std::filesystem::path& path, const CarmenReaderOptions& options = {},
                                   std::map<std::string, std::string>* params = nullptr);

// PARAM robot_frontlaser_offset (forward offset of the laser from the robot centre, m), 0 if absent
// or not a number: T_base_link_laser = (offset, 0, 0).
double FrontLaserOffset(const std::map<std::string, std::string>& params);

// True for the line types CarmenReader parses.
bool IsKnownCarmenLineType(std::string_view tag);

}  // namespace semnav::io
