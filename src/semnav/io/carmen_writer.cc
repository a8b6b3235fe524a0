#include "semnav/io/carmen_writer.h"

#include <fmt/format.h>
#include <zlib.h>

#include <cmath>
#include <iterator>

#include "semnav/core/angle.h"
#include "semnav/core/atomic_file.h"

namespace semnav::io {
namespace {

std::string Seconds(const Time& t) { return fmt::format("{:.6f}", t.seconds()); }
std::string PoseText(const Pose2& p) { return fmt::format("{:.6f} {:.6f} {:.6f}", p.x(), p.y(), p.theta()); }

}  // namespace

CarmenWriter::CarmenWriter(std::filesystem::path path, std::string hostname)
    : path_(std::move(path)), hostname_(std::move(hostname)) {
  SEMNAV_CHECK(!hostname_.empty() && hostname_.find_first_of(" \t\n") == std::string::npos,
               "CARMEN hostname must be one non-empty word");
}

void CarmenWriter::WriteComment(const std::string& text) {
  SEMNAV_CHECK(text.find('\n') == std::string::npos, "a CARMEN comment is one line");
  text_ += "# " + text + "\n";
}

void CarmenWriter::WriteParam(const std::string& name, const std::string& value, const Time& stamp) {
  text_ += fmt::format("PARAM {} {} {} {}\n", name, value, hostname_, Seconds(stamp));
}

void CarmenWriter::AppendTail(const Time& stamp) {
  const std::string t = Seconds(stamp);
  fmt::format_to(std::back_inserter(text_), " {} {} {}\n", t, hostname_, t);
}

void CarmenWriter::AppendRanges(const msg::LaserScan& scan) {
  for (float r : scan.ranges) {
    // +inf is ROS's "no return" (REP-117); CARMEN writes the sensor maximum instead.
    const float value = (std::isinf(r) && r > 0) ? scan.range_max : r;
    fmt::format_to(std::back_inserter(text_), " {}", value);
  }
}

void CarmenWriter::WriteOdometry(const msg::Odometry& odometry, double accel) {
  fmt::format_to(std::back_inserter(text_), "ODOM {} {:.6f} {:.6f} {:.6f}", PoseText(odometry.pose),
                 odometry.twist.linear_x, odometry.twist.angular_z, accel);
  AppendTail(odometry.header.stamp);
}

Status CarmenWriter::WriteFlaser(const msg::LaserScan& scan, const Pose2& odom_pose, const Pose2& laser_pose) {
  const std::size_t n = scan.ranges.size();
  const double expected_increment = n > 1 ? kPi / static_cast<double>(n - 1) : 0.0;
  constexpr double kTolerance = 1e-5;
  if (std::abs(scan.angle_min + kPi / 2) > kTolerance || std::abs(scan.angle_max - kPi / 2) > kTolerance ||
      std::abs(scan.angle_increment - expected_increment) > kTolerance) {
    return MakeError(ErrorCode::kInvalidArgument,
                     "FLASER needs beams from -90 to +90 degrees evenly spaced (use ROBOTLASER1 for other "
                     "geometries)")
        .WithFile(path_.string());
  }
  if (flaser_range_max_ && *flaser_range_max_ != scan.range_max) {
    return MakeError(ErrorCode::kInvalidArgument,
                     fmt::format("FLASER range_max {} differs from the log's {}", scan.range_max, *flaser_range_max_))
        .WithFile(path_.string());
  }
  if (!flaser_range_max_) {
    flaser_range_max_ = scan.range_max;
    WriteParam("robot_front_laser_max", fmt::format("{}", scan.range_max), scan.header.stamp);
  }
  fmt::format_to(std::back_inserter(text_), "FLASER {}", n);
  AppendRanges(scan);
  fmt::format_to(std::back_inserter(text_), " {} {}", PoseText(laser_pose), PoseText(odom_pose));
  AppendTail(scan.header.stamp);
  return Status::Ok();
}

void CarmenWriter::WriteRobotLaser(const msg::LaserScan& scan, const Pose2& odom_pose, const Pose2& laser_pose) {
  const std::size_t n = scan.ranges.size();
  const double fov = scan.angle_increment * static_cast<double>(n > 0 ? n - 1 : 0);
  // laser_type 99 = "unknown" for CARMEN; accuracy 0; remission_mode 0 unless intensities are given.
  fmt::format_to(std::back_inserter(text_), "ROBOTLASER1 99 {:.9g} {:.9g} {:.9g} {} 0 {} {}", scan.angle_min, fov,
                 scan.angle_increment, scan.range_max, scan.intensities.empty() ? 0 : 1, n);
  AppendRanges(scan);
  fmt::format_to(std::back_inserter(text_), " {}", scan.intensities.size());
  for (float e : scan.intensities) fmt::format_to(std::back_inserter(text_), " {}", e);
  fmt::format_to(std::back_inserter(text_), " {} {} 0 0 0 0 0", PoseText(laser_pose), PoseText(odom_pose));
  AppendTail(scan.header.stamp);
}

void CarmenWriter::WriteTicks(const msg::WheelTicks& ticks) {
  fmt::format_to(std::back_inserter(text_), "SEMNAV_TICKS {} {}", ticks.left, ticks.right);
  AppendTail(ticks.header.stamp);
}

Status CarmenWriter::Close() {
  if (path_.extension() == ".gz") {
    Result<std::string> compressed = GzipCompress(text_);
    if (!compressed.ok()) return Error(compressed.error()).WithFile(path_.string());
    return WriteFileAtomically(path_, *compressed);
  }
  return WriteFileAtomically(path_, text_);
}

Result<std::string> GzipCompress(std::string_view data) {
  z_stream stream{};
  // windowBits 15 + 16 selects the gzip wrapper (zlib.h, deflateInit2).
  if (deflateInit2(&stream, Z_DEFAULT_COMPRESSION, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY) != Z_OK) {
    return MakeError(ErrorCode::kIoError, "zlib deflateInit2 failed");
  }
  std::string out(deflateBound(&stream, static_cast<uLong>(data.size())), '\0');
  stream.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data.data()));
  stream.avail_in = static_cast<uInt>(data.size());
  stream.next_out = reinterpret_cast<Bytef*>(out.data());
  stream.avail_out = static_cast<uInt>(out.size());
  const int rc = deflate(&stream, Z_FINISH);
  out.resize(stream.total_out);
  deflateEnd(&stream);
  if (rc != Z_STREAM_END) return MakeError(ErrorCode::kIoError, "zlib deflate failed");
  return out;
}

}  // namespace semnav::io
