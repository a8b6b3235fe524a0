#include "semnav/io/carmen_log.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "semnav/core/angle.h"
#include "semnav/core/testing/shared_data.h"
#include "semnav/io/carmen_writer.h"

namespace semnav::io {
namespace {

using semnav::testing::TemporaryDirectory;

std::filesystem::path WriteText(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// Reads every record and returns the error message (empty if none).
std::string ReadAllError(const std::filesystem::path& path, const CarmenReaderOptions& options = {}) {
  try {
    CarmenReader reader(path, options);
    CarmenRecord record;
    while (reader.Next(&record)) {
    }
  } catch (const SemnavError& e) {
    return e.what();
  }
  return "";
}

const char* kMixedLog =
    "# a comment\n"
    "PARAM robot_frontlaser_offset 0.000000 nohost 10.000000\n"
    "ODOM 1.0 2.0 0.5 0.3 -0.1 0 10.5 hostA 10.6\n"
    "FLASER 3 1.5 81.83 0.00 0.1 0.2 0.3 1.1 2.1 0.4 10.25 hostA 10.26\r\n"
    "NEFF 99.5\n"
    "\n"
    "ROBOTLASER1 0 -1.0 2.0 1.0 30.0 0.01 0 3 1.0 2.0 30.0 1 0.5 4 5 0.1 6 7 0.2 0.1 0.0 0 0 0 9.0 hostB 9.1\n"
    "RAWLASER2 0 -0.5 1.0 0.5 20.0 0.01 0 3 2.0 3.0 4.0 0 8.0 hostC 8.1\n"
    "SEMNAV_TICKS 1200 -35 7.5 sim 7.5\n";

TEST(CarmenReader, ReadsEveryLineTypeInFileOrder) {
  TemporaryDirectory dir;
  const auto path = WriteText(dir.path() / "mixed.clf", kMixedLog);
  CarmenReader reader(path);
  CarmenRecord r;

  ASSERT_TRUE(reader.Next(&r));
  EXPECT_EQ(r.type, CarmenRecordType::kParam);
  EXPECT_EQ(r.line, 2);
  EXPECT_EQ(r.param.name, "robot_frontlaser_offset");
  EXPECT_EQ(r.param.value, "0.000000");

  ASSERT_TRUE(reader.Next(&r));
  EXPECT_EQ(r.type, CarmenRecordType::kOdometry);
  EXPECT_TRUE(r.odometry.pose.isApprox(Pose2(1.0, 2.0, 0.5)));
  EXPECT_DOUBLE_EQ(r.odometry.twist.linear_x, 0.3);
  EXPECT_DOUBLE_EQ(r.odometry.twist.angular_z, -0.1);
  EXPECT_EQ(r.odometry.header.stamp, Time::FromSeconds(10.5));
  EXPECT_EQ(r.odometry.header.frame_id, "odom");
  EXPECT_EQ(r.hostname, "hostA");
  EXPECT_DOUBLE_EQ(r.logger_timestamp, 10.6);

  ASSERT_TRUE(reader.Next(&r));  // FLASER with a CRLF ending
  ASSERT_EQ(r.type, CarmenRecordType::kLaser);
  EXPECT_EQ(r.line, 4);
  EXPECT_EQ(r.laser.tag, "FLASER");
  ASSERT_EQ(r.laser.scan.ranges.size(), 3u);
  EXPECT_FLOAT_EQ(r.laser.scan.ranges[0], 1.5f);
  EXPECT_TRUE(r.laser.laser_pose.isApprox(Pose2(0.1, 0.2, 0.3)));
  EXPECT_TRUE(r.laser.odom_pose.isApprox(Pose2(1.1, 2.1, 0.4)));
  EXPECT_EQ(r.laser.scan.header.stamp, Time::FromSeconds(10.25));
  // Timestamp 10.25 < 10.5 of the ODOM line before it: file order is kept.

  ASSERT_TRUE(reader.Next(&r));  // NEFF and the empty line are skipped
  EXPECT_EQ(r.laser.tag, "ROBOTLASER1");
  EXPECT_EQ(r.line, 7);
  EXPECT_FLOAT_EQ(r.laser.scan.angle_min, -1.0f);
  EXPECT_FLOAT_EQ(r.laser.scan.angle_increment, 1.0f);
  EXPECT_FLOAT_EQ(r.laser.scan.angle_max, 1.0f);
  EXPECT_FLOAT_EQ(r.laser.scan.range_max, 30.0f);
  EXPECT_FALSE(r.laser.scan.IsHit(2));  // 30.0 = maximum_range: no return
  EXPECT_TRUE(r.laser.scan.IsHit(1));
  ASSERT_EQ(r.laser.scan.intensities.size(), 1u);
  EXPECT_TRUE(r.laser.laser_pose.isApprox(Pose2(4, 5, 0.1)));
  EXPECT_TRUE(r.laser.odom_pose.isApprox(Pose2(6, 7, 0.2)));
  EXPECT_EQ(r.laser.scan.header.stamp, Time::FromSeconds(9.0));

  ASSERT_TRUE(reader.Next(&r));
  EXPECT_EQ(r.laser.tag, "RAWLASER2");
  EXPECT_FALSE(r.laser.has_pose);
  EXPECT_EQ(r.laser.scan.ranges.size(), 3u);
  EXPECT_EQ(r.hostname, "hostC");

  ASSERT_TRUE(reader.Next(&r));
  EXPECT_EQ(r.type, CarmenRecordType::kWheelTicks);
  EXPECT_EQ(r.ticks.left, 1200);
  EXPECT_EQ(r.ticks.right, -35);
  EXPECT_EQ(r.ticks.header.stamp, Time::FromSeconds(7.5));

  EXPECT_FALSE(reader.Next(&r));
  EXPECT_EQ(reader.comment_lines(), 1);
  EXPECT_EQ(reader.unknown_lines(), 1);
  EXPECT_EQ(reader.line_counts().at("NEFF"), 1);
  EXPECT_EQ(reader.line_counts().at("FLASER"), 1);
  EXPECT_EQ(reader.line_counts().size(), 7u);
}

TEST(CarmenReader, FlaserGeometryAndNoReturnReadings) {
  TemporaryDirectory dir;
  std::string line = "FLASER 180";
  for (int i = 0; i < 180; ++i) line += i == 7 ? " 50.00" : " 2.5";
  line += " 0 0 0 0 0 0 1.0 h 1.0\n";
  const auto path = WriteText(dir.path() / "geometry.clf", line);
  const auto scans = LoadScans(path);
  ASSERT_EQ(scans.size(), 1u);
  const msg::LaserScan& scan = scans[0].scan;
  EXPECT_FLOAT_EQ(scan.angle_min, static_cast<float>(-kPi / 2));
  EXPECT_FLOAT_EQ(scan.angle_max, static_cast<float>(kPi / 2));
  EXPECT_NEAR(scan.BeamAngle(179), kPi / 2, 1e-5);
  EXPECT_NEAR(scan.BeamAngle(90), DegToRad(90.0 * 180.0 / 179.0 - 90.0), 1e-5);
  // Without a PARAM the largest reading of the log is the sensor maximum: kept, but not a hit.
  EXPECT_FLOAT_EQ(scan.range_max, 50.0f);
  EXPECT_FLOAT_EQ(scan.ranges[7], 50.0f);
  EXPECT_FALSE(scan.IsHit(7));
  EXPECT_TRUE(scan.IsHit(6));

  // PARAM robot_front_laser_max wins over the largest reading, even when it comes later.
  const auto with_param = WriteText(dir.path() / "param.clf", line + "PARAM robot_front_laser_max 80.0 h 2.0\n");
  EXPECT_FLOAT_EQ(LoadScans(with_param)[0].scan.range_max, 80.0f);
  EXPECT_TRUE(LoadScans(with_param)[0].scan.IsHit(7));
  // And the option wins over both.
  CarmenReaderOptions options;
  options.flaser_range_max = 40.0;
  EXPECT_FLOAT_EQ(LoadScans(with_param, options)[0].scan.range_max, 40.0f);
}

TEST(CarmenReader, ReadsGzipLikePlain) {
  TemporaryDirectory dir;
  const auto plain = WriteText(dir.path() / "mixed.clf", kMixedLog);
  const auto gz = dir.path() / "mixed.clf.gz";
  WriteText(gz, GzipCompress(kMixedLog).value());
  const auto a = LoadScans(plain);
  const auto b = LoadScans(gz);
  ASSERT_EQ(a.size(), 2u);  // FLASER + ROBOTLASER1 (RAWLASER has no pose)
  ASSERT_EQ(b.size(), a.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].scan.ranges, b[i].scan.ranges);
    EXPECT_EQ(a[i].line, b[i].line);
  }
}

struct BadLine {
  const char* name;
  std::string text;
  std::string error;  // expected message after "<file>:"
};

class CarmenBadInput : public ::testing::TestWithParam<BadLine> {};

TEST_P(CarmenBadInput, GivesTheLineNumberedError) {
  TemporaryDirectory dir;
  const auto path = WriteText(dir.path() / "bad.clf", "# header\nODOM 0 0 0 0 0 0 1.0 h 1.0\n" + GetParam().text);
  EXPECT_EQ(ReadAllError(path), path.string() + ":" + GetParam().error);
}

INSTANTIATE_TEST_SUITE_P(
    AllCases, CarmenBadInput,
    ::testing::Values(
        BadLine{"TruncatedFlaser", "FLASER 5 1.0 2.0 3.0 4.0\n", "3: FLASER: truncated line: 6 of 16 fields (5 beams)"},
        BadLine{"TruncatedMidPose", "FLASER 2 1.0 2.0 0 0 0 0 0",
                "3: FLASER: truncated line: 9 of 13 fields (2 beams)"},
        BadLine{"NonNumericRange", "FLASER 3 1.0 abc 3.0 0 0 0 0 0 0 1.0 h 1.0\n",
                "3: FLASER range 2: 'abc' is not a number"},
        BadLine{"BeamCountTooLarge", "FLASER 4 1.0 2.0 3.0 0 0 0 0 0 0 1.0 h 1.0\n",
                "3: FLASER: beam count 4 does not match the 3 ranges on the line"},
        BadLine{"BeamCountTooSmall", "FLASER 2 1.0 2.0 3.0 0 0 0 0 0 0 1.0 h 1.0\n",
                "3: FLASER: beam count 2 does not match the 3 ranges on the line"},
        BadLine{"BeamCountNotInteger", "FLASER x 1.0\n", "3: FLASER beam count: 'x' is not an integer"},
        BadLine{"NanRange", "FLASER 3 1.0 nan 3.0 0 0 0 0 0 0 1.0 h 1.0\n",
                "3: FLASER range 2: not a finite number ('nan')"},
        BadLine{"NegativeRange", "FLASER 3 1.0 -2.0 3.0 0 0 0 0 0 0 1.0 h 1.0\n",
                "3: FLASER range 2: negative range -2.0"},
        BadLine{"BadPose", "FLASER 1 1.0 0 0 0 0 zero 0 1.0 h 1.0\n", "3: FLASER odom_y: 'zero' is not a number"},
        BadLine{"BadTimestamp", "FLASER 1 1.0 0 0 0 0 0 0 noon h 1.0\n",
                "3: FLASER ipc_timestamp: 'noon' is not a number"},
        BadLine{"TruncatedOdom", "ODOM 1 2 3 0 0\n", "3: ODOM: truncated line: 6 of 10 fields"},
        BadLine{"OdomTooLong", "ODOM 1 2 3 0 0 0 1 h 1 extra\n", "3: ODOM: 11 fields, 10 expected"},
        BadLine{"ParamWithoutValue", "PARAM name\n", "3: PARAM: needs a name and a value"},
        BadLine{"TicksNotInteger", "SEMNAV_TICKS 1.5 2 1.0 h 1.0\n", "3: SEMNAV_TICKS left: '1.5' is not an integer"},
        BadLine{"RobotLaserTruncated", "ROBOTLASER1 0 -1 2 1 30 0 0 3 1 2\n",
                "3: ROBOTLASER1: truncated line: 11 of 27 fields (3 beams)"}),
    [](const ::testing::TestParamInfo<BadLine>& info) { return info.param.name; });

TEST(CarmenReader, NonFiniteRangesCanBeKept) {
  TemporaryDirectory dir;
  const auto path = WriteText(dir.path() / "nan.clf", "FLASER 3 1.0 nan inf 0 0 0 0 0 0 1.0 h 1.0\n");
  CarmenReaderOptions options;
  options.allow_non_finite_ranges = true;
  options.flaser_range_max = 10.0;
  const auto scans = LoadScans(path, options);
  ASSERT_EQ(scans.size(), 1u);
  EXPECT_TRUE(std::isnan(scans[0].scan.ranges[1]));
  EXPECT_FALSE(scans[0].scan.IsHit(1));
  EXPECT_FALSE(scans[0].scan.IsHit(2));
  EXPECT_TRUE(scans[0].scan.IsHit(0));
}

TEST(CarmenReader, MissingAndTruncatedFiles) {
  TemporaryDirectory dir;
  const auto missing = dir.path() / "missing.clf";
  EXPECT_EQ(ReadAllError(missing), missing.string() + ": cannot open: No such file or directory");

  std::string big;
  for (int i = 0; i < 2000; ++i) big += "ODOM 1 2 3 0 0 0 1.0 h 1.0\n";
  std::string gz = GzipCompress(big).value();
  gz.resize(gz.size() / 2);
  const auto truncated = WriteText(dir.path() / "truncated.clf.gz", gz);
  const std::string error = ReadAllError(truncated);
  EXPECT_NE(error.find(truncated.string() + ":"), std::string::npos) << error;
  EXPECT_NE(error.find(": gzip data is truncated"), std::string::npos) << error;
}

}  // namespace
}  // namespace semnav::io
