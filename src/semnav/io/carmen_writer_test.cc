#include "semnav/io/carmen_writer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "semnav/core/angle.h"
#include "semnav/core/testing/shared_data.h"
#include "semnav/io/carmen_log.h"

namespace semnav::io {
namespace {

msg::LaserScan FlaserScan(std::size_t n, double stamp_s) {
  msg::LaserScan scan;
  scan.header.stamp = Time::FromSeconds(stamp_s);
  scan.angle_min = static_cast<float>(-kPi / 2);
  scan.angle_max = static_cast<float>(kPi / 2);
  scan.angle_increment = static_cast<float>(kPi / static_cast<double>(n - 1));
  scan.range_min = 0.01f;
  scan.range_max = 30.0f;
  for (std::size_t i = 0; i < n; ++i) scan.ranges.push_back(0.5f + 0.013f * static_cast<float>(i));
  return scan;
}

TEST(CarmenWriter, RoundTripsThroughTheReaderInFileOrder) {
  for (const char* name : {"sim.clf", "sim.clf.gz"}) {
    semnav::testing::TemporaryDirectory dir;
    const auto path = dir.path() / name;
    CarmenWriter writer(path, "sim");
    writer.WriteComment("simulated");
    msg::Odometry odom;
    odom.pose = Pose2(1.25, -2.5, 3.0);
    odom.twist.linear_x = 0.4;
    odom.header.stamp = Time::FromSeconds(1000.000001);
    writer.WriteOdometry(odom);
    msg::LaserScan scan = FlaserScan(181, 999.5);  // earlier than the ODOM line: order must be kept
    scan.ranges[3] = std::numeric_limits<float>::infinity();
    ASSERT_TRUE(writer.WriteFlaser(scan, Pose2(1.2, -2.4, 2.9), Pose2(1.0, 1.0, 0.1)).ok());
    msg::WheelTicks ticks;
    ticks.left = 123456789012;
    ticks.right = -7;
    ticks.header.stamp = Time::FromSeconds(1000.5);
    writer.WriteTicks(ticks);
    ASSERT_TRUE(writer.Close().ok());

    CarmenReader reader(path);
    EXPECT_FLOAT_EQ(reader.flaser_range_max(), 30.0f);  // from the PARAM the writer added
    CarmenRecord r;
    ASSERT_TRUE(reader.Next(&r));
    EXPECT_EQ(r.type, CarmenRecordType::kOdometry);
    EXPECT_TRUE(r.odometry.pose.isApprox(odom.pose, 1e-6));
    EXPECT_EQ(r.odometry.header.stamp, odom.header.stamp);
    ASSERT_TRUE(reader.Next(&r));
    EXPECT_EQ(r.type, CarmenRecordType::kParam);
    EXPECT_EQ(r.param.name, "robot_front_laser_max");
    ASSERT_TRUE(reader.Next(&r));
    ASSERT_EQ(r.type, CarmenRecordType::kLaser);
    EXPECT_EQ(r.laser.scan.header.stamp, scan.header.stamp);
    EXPECT_FLOAT_EQ(r.laser.scan.ranges[3], 30.0f);  // +inf became the sensor maximum ...
    EXPECT_FALSE(r.laser.scan.IsHit(3));             // ... which is not a hit
    scan.ranges[3] = 30.0f;
    EXPECT_EQ(r.laser.scan.ranges, scan.ranges);  // bit-identical floats
    EXPECT_FLOAT_EQ(r.laser.scan.angle_increment, scan.angle_increment);
    EXPECT_TRUE(r.laser.odom_pose.isApprox(Pose2(1.2, -2.4, 2.9), 1e-6));
    EXPECT_TRUE(r.laser.laser_pose.isApprox(Pose2(1.0, 1.0, 0.1), 1e-6));
    ASSERT_TRUE(reader.Next(&r));
    EXPECT_EQ(r.type, CarmenRecordType::kWheelTicks);
    EXPECT_EQ(r.ticks.left, ticks.left);
    EXPECT_EQ(r.ticks.right, ticks.right);
    EXPECT_EQ(r.ticks.header.stamp, ticks.header.stamp);
    EXPECT_FALSE(reader.Next(&r));
  }
}

TEST(CarmenWriter, RobotLaserKeepsAnyGeometry) {
  semnav::testing::TemporaryDirectory dir;
  const auto path = dir.path() / "robotlaser.clf";
  CarmenWriter writer(path);
  msg::LaserScan scan;
  scan.angle_min = -2.0f;
  scan.angle_increment = 0.01f;
  scan.angle_max = scan.angle_min + 399 * scan.angle_increment;
  scan.range_max = 12.0f;
  scan.ranges.assign(400, 3.25f);
  scan.header.stamp = Time::FromSeconds(5.0);
  EXPECT_FALSE(writer.WriteFlaser(scan, Pose2(), Pose2()).ok());  // not FLASER geometry
  writer.WriteRobotLaser(scan, Pose2(1, 2, 0.5), Pose2(1.1, 2, 0.5));
  ASSERT_TRUE(writer.Close().ok());
  const auto scans = LoadScans(path);
  ASSERT_EQ(scans.size(), 1u);
  EXPECT_EQ(scans[0].tag, "ROBOTLASER1");
  EXPECT_FLOAT_EQ(scans[0].scan.angle_min, -2.0f);
  EXPECT_FLOAT_EQ(scans[0].scan.angle_increment, 0.01f);
  EXPECT_FLOAT_EQ(scans[0].scan.range_max, 12.0f);
  EXPECT_EQ(scans[0].scan.ranges, scan.ranges);
  EXPECT_TRUE(scans[0].odom_pose.isApprox(Pose2(1, 2, 0.5), 1e-6));
}

TEST(CarmenWriter, RejectsAChangingFlaserRangeMax) {
  semnav::testing::TemporaryDirectory dir;
  CarmenWriter writer(dir.path() / "x.clf");
  msg::LaserScan scan = FlaserScan(180, 1.0);
  ASSERT_TRUE(writer.WriteFlaser(scan, Pose2(), Pose2()).ok());
  scan.range_max = 20.0f;
  const Status status = writer.WriteFlaser(scan, Pose2(), Pose2());
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.error().message.find("range_max 20 differs from the log's 30"), std::string::npos);
}

}  // namespace
}  // namespace semnav::io
