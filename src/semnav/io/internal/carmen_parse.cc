#include "semnav/io/internal/carmen_parse.h"

#include <fmt/format.h>

#include <cmath>
#include <string>

#include "semnav/core/angle.h"

namespace semnav::io::internal {
namespace {

using Tokens = std::vector<std::string_view>;

// A line longer than this many beams is certainly not a laser scan (guards huge allocations).
constexpr std::int64_t kMaxBeams = 100000;

std::string Field(std::string_view tag, std::string_view name) { return fmt::format("{} {}", tag, name); }

double ParseFinite(std::string_view token, const CarmenLineContext& c, std::string_view tag, std::string_view name) {
  const double v = ParseDouble(token, c.where, Field(tag, name));
  if (!std::isfinite(v)) {
    ThrowParseError(c.where, Field(tag, name), fmt::format("not a finite number ('{}')", token));
  }
  return v;
}

// The common end of every line: ipc_timestamp ipc_hostname logger_timestamp, starting at t[i].
Time ParseTail(const Tokens& t, std::size_t i, const CarmenLineContext& c, CarmenRecord* r) {
  const std::string_view tag = t[0];
  const double ipc = ParseFinite(t[i], c, tag, "ipc_timestamp");
  r->hostname.assign(t[i + 1]);
  r->logger_timestamp = ParseFinite(t[i + 2], c, tag, "logger_timestamp");
  return Time::FromSeconds(ipc);
}

// A well-formed line ends in "<number> <hostname> <number>" (the hostname is its only word).
bool TailLooksIntact(const Tokens& t) {
  double v = 0.0;
  const std::size_t n = t.size();
  return n >= 4 && TryParseDouble(t[n - 1], &v) && !TryParseDouble(t[n - 2], &v) && TryParseDouble(t[n - 3], &v);
}

// Explains a field-count mismatch of a line whose beam count says `beams` (expected `expected` fields).
[[noreturn]] void ThrowCountMismatch(const Tokens& t, std::int64_t beams, std::size_t expected,
                                     const CarmenLineContext& c) {
  const std::string_view tag = t[0];
  const auto ranges_on_line = static_cast<std::int64_t>(t.size()) - static_cast<std::int64_t>(expected - beams);
  if (TailLooksIntact(t) && ranges_on_line >= 0) {
    ThrowParseError(c.where, std::string(tag),
                    fmt::format("beam count {} does not match the {} ranges on the line", beams, ranges_on_line));
  }
  if (t.size() < expected) {
    ThrowParseError(c.where, std::string(tag),
                    fmt::format("truncated line: {} of {} fields ({} beams)", t.size(), expected, beams));
  }
  ThrowParseError(c.where, std::string(tag),
                  fmt::format("{} fields, {} expected for {} beams", t.size(), expected, beams));
}

std::int64_t ParseBeamCount(const Tokens& t, std::size_t i, const CarmenLineContext& c, std::string_view name) {
  const std::string_view tag = t[0];
  if (t.size() <= i) {
    ThrowParseError(c.where, std::string(tag), fmt::format("truncated line: ends before the {}", name));
  }
  const std::int64_t n = ParseInt(t[i], c.where, Field(tag, name));
  if (n < 0 || n > kMaxBeams) {
    ThrowParseError(c.where, Field(tag, name), fmt::format("{} is out of range [0, {}]", n, kMaxBeams));
  }
  return n;
}

// Parses n readings t[first .. first + n) into `out` (range or remission values).
void ParseReadings(const Tokens& t, std::size_t first, std::int64_t n, bool are_ranges, const CarmenLineContext& c,
                   std::vector<float>* out) {
  out->resize(static_cast<std::size_t>(n));
  const std::string_view tag = t[0];
  const char* name = are_ranges ? "range" : "remission";
  for (std::int64_t k = 0; k < n; ++k) {
    const std::string_view token = t[first + static_cast<std::size_t>(k)];
    double v = 0.0;
    if (!TryParseDouble(token, &v)) {
      ThrowParseError(c.where, Field(tag, fmt::format("{} {}", name, k + 1)),
                      fmt::format("'{}' is not a number", token));
    }
    if (are_ranges && !std::isfinite(v) && !c.options->allow_non_finite_ranges) {
      ThrowParseError(c.where, Field(tag, fmt::format("{} {}", name, k + 1)),
                      fmt::format("not a finite number ('{}')", token));
    }
    if (are_ranges && v < 0.0) {
      ThrowParseError(c.where, Field(tag, fmt::format("{} {}", name, k + 1)), fmt::format("negative range {}", token));
    }
    (*out)[static_cast<std::size_t>(k)] = static_cast<float>(v);
  }
}

Pose2 ParsePose(const Tokens& t, std::size_t i, const CarmenLineContext& c, std::string_view x, std::string_view y,
                std::string_view theta) {
  const std::string_view tag = t[0];
  return Pose2(ParseFinite(t[i], c, tag, x), ParseFinite(t[i + 1], c, tag, y), ParseFinite(t[i + 2], c, tag, theta));
}

void RequireFieldCount(const Tokens& t, std::size_t expected, const CarmenLineContext& c) {
  if (t.size() == expected) return;
  if (t.size() < expected) {
    ThrowParseError(c.where, std::string(t[0]), fmt::format("truncated line: {} of {} fields", t.size(), expected));
  }
  ThrowParseError(c.where, std::string(t[0]), fmt::format("{} fields, {} expected", t.size(), expected));
}

void FillLaserHeader(const Tokens& t, CarmenRecord* r) {
  r->type = CarmenRecordType::kLaser;
  r->laser.tag.assign(t[0]);
  r->laser.line = r->line;
  r->laser.scan.header.frame_id = msg::kLaserFrame;
  r->laser.scan.time_increment = 0.0f;
  r->laser.scan.scan_time = 0.0f;
}

}  // namespace

void ParseParamLine(const Tokens& t, const CarmenLineContext& c, CarmenRecord* r) {
  if (t.size() < 3) ThrowParseError(c.where, "PARAM", "needs a name and a value");
  r->type = CarmenRecordType::kParam;
  r->param.name.assign(t[1]);
  r->param.value.assign(t[2]);
  // Two layouts exist: "name value host logger_ts" (rebuilt logs) and
  // "name value ipc_ts host logger_ts" (freiburg-campus). Neither timestamp is used for timing.
  r->hostname.clear();
  r->logger_timestamp = 0.0;
  if (t.size() >= 5) {
    r->hostname.assign(t[t.size() - 2]);
    TryParseDouble(t.back(), &r->logger_timestamp);
  }
}

void ParseOdomLine(const Tokens& t, const CarmenLineContext& c, CarmenRecord* r) {
  RequireFieldCount(t, 10, c);
  r->type = CarmenRecordType::kOdometry;
  msg::Odometry& odom = r->odometry;
  odom.header.frame_id = msg::kOdomFrame;
  odom.child_frame_id = msg::kBaseLinkFrame;
  odom.pose = ParsePose(t, 1, c, "x", "y", "theta");
  odom.twist.linear_x = ParseFinite(t[4], c, "ODOM", "tv");
  odom.twist.angular_z = ParseFinite(t[5], c, "ODOM", "rv");
  r->odometry_accel = ParseFinite(t[6], c, "ODOM", "accel");
  odom.header.stamp = ParseTail(t, 7, c, r);
}

void ParseFlaserLine(const Tokens& t, const CarmenLineContext& c, CarmenRecord* r) {
  const std::int64_t n = ParseBeamCount(t, 1, c, "beam count");
  const std::size_t expected = static_cast<std::size_t>(n) + 11;
  if (t.size() != expected) ThrowCountMismatch(t, n, expected, c);
  FillLaserHeader(t, r);
  msg::LaserScan& scan = r->laser.scan;
  ParseReadings(t, 2, n, /*are_ranges=*/true, c, &scan.ranges);
  scan.intensities.clear();
  // The reader's FLASER convention (carmen_log.h): n beams from -90 to +90 degrees inclusive.
  scan.angle_min = static_cast<float>(-kPi / 2.0);
  scan.angle_max = static_cast<float>(kPi / 2.0);
  scan.angle_increment = n > 1 ? static_cast<float>(kPi / static_cast<double>(n - 1)) : 0.0f;
  scan.range_min = static_cast<float>(c.options->range_min);
  scan.range_max = static_cast<float>(c.flaser_range_max);
  const std::size_t p = 2 + static_cast<std::size_t>(n);
  r->laser.has_pose = true;
  r->laser.laser_pose = ParsePose(t, p, c, "x", "y", "theta");
  r->laser.odom_pose = ParsePose(t, p + 3, c, "odom_x", "odom_y", "odom_theta");
  scan.header.stamp = ParseTail(t, p + 6, c, r);
}

void ParseRobotLaserLine(const Tokens& t, bool with_pose, const CarmenLineContext& c, CarmenRecord* r) {
  const std::string_view tag = t[0];
  if (t.size() < 9) {
    ThrowParseError(c.where, std::string(tag),
                    fmt::format("truncated line: {} fields, the header alone has 9", t.size()));
  }
  ParseInt(t[1], c.where, Field(tag, "laser_type"));
  const double start_angle = ParseFinite(t[2], c, tag, "start_angle");
  ParseFinite(t[3], c, tag, "field_of_view");
  const double resolution = ParseFinite(t[4], c, tag, "angular_resolution");
  const double max_range = ParseFinite(t[5], c, tag, "maximum_range");
  ParseFinite(t[6], c, tag, "accuracy");
  ParseInt(t[7], c.where, Field(tag, "remission_mode"));
  const std::int64_t n = ParseBeamCount(t, 8, c, "num_readings");
  const std::size_t after_ranges = 9 + static_cast<std::size_t>(n);
  const std::size_t pose_fields = with_pose ? 11 : 0;
  if (t.size() <= after_ranges) ThrowCountMismatch(t, n, after_ranges + 1 + pose_fields + 3, c);
  const std::int64_t m = ParseBeamCount(t, after_ranges, c, "num_remissions");
  const std::size_t expected = after_ranges + 1 + static_cast<std::size_t>(m) + pose_fields + 3;
  if (t.size() != expected) ThrowCountMismatch(t, n + m, expected, c);

  FillLaserHeader(t, r);
  msg::LaserScan& scan = r->laser.scan;
  ParseReadings(t, 9, n, /*are_ranges=*/true, c, &scan.ranges);
  ParseReadings(t, after_ranges + 1, m, /*are_ranges=*/false, c, &scan.intensities);
  scan.angle_min = static_cast<float>(start_angle);
  scan.angle_increment = static_cast<float>(resolution);
  scan.angle_max = static_cast<float>(start_angle + resolution * static_cast<double>(n > 0 ? n - 1 : 0));
  scan.range_min = static_cast<float>(c.options->range_min);
  scan.range_max = static_cast<float>(max_range);
  std::size_t i = after_ranges + 1 + static_cast<std::size_t>(m);
  r->laser.has_pose = with_pose;
  if (with_pose) {
    r->laser.laser_pose = ParsePose(t, i, c, "laser_pose_x", "laser_pose_y", "laser_pose_theta");
    r->laser.odom_pose = ParsePose(t, i + 3, c, "robot_pose_x", "robot_pose_y", "robot_pose_theta");
    for (std::size_t k = i + 6; k < i + 11; ++k) ParseFinite(t[k], c, tag, "velocity / safety field");
    i += 11;
  } else {
    r->laser.laser_pose = Pose2();
    r->laser.odom_pose = Pose2();
  }
  scan.header.stamp = ParseTail(t, i, c, r);
}

void ParseTicksLine(const Tokens& t, const CarmenLineContext& c, CarmenRecord* r) {
  RequireFieldCount(t, 6, c);
  r->type = CarmenRecordType::kWheelTicks;
  r->ticks.left = ParseInt(t[1], c.where, "SEMNAV_TICKS left");
  r->ticks.right = ParseInt(t[2], c.where, "SEMNAV_TICKS right");
  r->ticks.header.frame_id = msg::kBaseLinkFrame;
  r->ticks.header.stamp = ParseTail(t, 3, c, r);
}

bool ScanFlaserMax(const Tokens& t, double* max_reading) {
  if (t.size() < 2) return false;
  std::int64_t n = 0;
  double count = 0.0;
  if (!TryParseDouble(t[1], &count) || count < 0 || count > kMaxBeams) return false;
  n = static_cast<std::int64_t>(count);
  if (t.size() < static_cast<std::size_t>(n) + 2) return false;
  bool any = false;
  for (std::int64_t k = 0; k < n; ++k) {
    double v = 0.0;
    if (TryParseDouble(t[2 + static_cast<std::size_t>(k)], &v) && std::isfinite(v) && v > *max_reading) {
      *max_reading = v;
      any = true;
    }
  }
  return any;
}

}  // namespace semnav::io::internal
