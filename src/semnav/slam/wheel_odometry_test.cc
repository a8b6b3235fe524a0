#include "semnav/slam/wheel_odometry.h"
#include "semnav/slam/odometry_interpolator.h"

#include <gtest/gtest.h>

namespace semnav::slam {
namespace {

WheelOdometryOptions PaperRobot() {
  WheelOdometryOptions o;
  o.encoder_resolution = 1000.0;  // P
  o.gear_ratio = 10.0;            // eta
  o.wheel_diameter = 0.2;         // D
  o.wheel_base = 0.5;             // W
  return o;
}

msg::WheelTicks Ticks(std::int64_t left, std::int64_t right) {
  msg::WheelTicks t;
  t.left = left;
  t.right = right;
  return t;
}

TEST(WheelOdometry, MetresPerTickIsEquationOne) {
  // delta = pi D / (eta P) = pi 0.2 / 10000.
  EXPECT_NEAR(PaperRobot().MetresPerTick(), kPi * 2e-5, 1e-15);
}

TEST(WheelOdometry, HandComputedTickSequence) {
  WheelOdometry odometry(PaperRobot());
  odometry.Update(Ticks(0, 0));  // reference counts
  // 1) both wheels 10000 ticks: Delta D = 10000 pi 2e-5 = 0.2 pi, Delta theta = 0.
  Pose2 p = odometry.Update(Ticks(10000, 10000));
  EXPECT_NEAR(p.x(), 0.2 * kPi, 1e-12);
  EXPECT_NEAR(p.y(), 0.0, 1e-12);
  EXPECT_NEAR(p.theta(), 0.0, 1e-12);
  // 2) right wheel only, 1000 ticks: right travel 0.02 pi, Delta D = 0.01 pi, Delta theta = 0.02 pi / 0.5
  //    = 0.04 pi. Eq. 4 moves along theta_t + Delta theta = 0.04 pi (not along theta_t = 0).
  p = odometry.Update(Ticks(10000, 11000));
  EXPECT_NEAR(p.x(), 0.2 * kPi + 0.01 * kPi * std::cos(0.04 * kPi), 1e-12);
  EXPECT_NEAR(p.y(), 0.01 * kPi * std::sin(0.04 * kPi), 1e-12);
  EXPECT_GT(p.y(), 3.9e-3);  // 0.0314159 * sin(0.125664) = 0.0039375
  EXPECT_NEAR(p.theta(), 0.04 * kPi, 1e-12);
  // 3) turn in place: left -500, right +500: Delta D = 0, Delta theta = 0.02 pi / 0.5 = 0.04 pi.
  p = odometry.Update(Ticks(9500, 11500));
  EXPECT_NEAR(p.x(), 0.2 * kPi + 0.01 * kPi * std::cos(0.04 * kPi), 1e-12);
  EXPECT_NEAR(p.theta(), 0.08 * kPi, 1e-12);
}

TEST(WheelOdometry, InvalidOptionNamesTheField) {
  WheelOdometryOptions o = PaperRobot();
  o.wheel_base = 0.0;
  const Status s = o.Validate();
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().field, "wheel_base");
}

}  // namespace
}  // namespace semnav::slam

// OdometryInterpolator (odometry_interpolator.h): a FLASER line's stale copy of the previous ODOM
// pose is replaced by the odometry at the scan's own time.
namespace semnav::slam {
namespace {

io::CarmenLaser ScanAt(double stamp, const Pose2& embedded) {
  io::CarmenLaser scan;
  scan.scan.header.stamp = Time::FromSeconds(stamp);
  scan.has_pose = true;
  scan.odom_pose = embedded;
  return scan;
}

TEST(OdometryInterpolator, InterpolatesTheStaleCopyAtTheScanTime) {
  OdometryInterpolator interpolator({});
  io::CarmenLaser out;
  interpolator.AddOdometry(Time::FromSeconds(10.0), Pose2(1.0, 2.0, 0.1));
  interpolator.AddScan(ScanAt(10.05, Pose2(1.0, 2.0, 0.1)));  // stale copy: 1/4 of the way on
  interpolator.AddScan(ScanAt(10.1, Pose2(5.0, 5.0, 0.0)));   // not a copy: kept as it is
  EXPECT_FALSE(interpolator.Pop(&out));                        // both wait for the next ODOM line
  interpolator.AddOdometry(Time::FromSeconds(10.2), Pose2(1.2, 2.4, 0.3));
  ASSERT_TRUE(interpolator.Pop(&out));
  EXPECT_NEAR(out.odom_pose.x(), 1.05, 1e-9);
  EXPECT_NEAR(out.odom_pose.y(), 2.1, 1e-9);
  EXPECT_NEAR(out.odom_pose.theta(), 0.15, 1e-9);
  ASSERT_TRUE(interpolator.Pop(&out));
  EXPECT_TRUE(out.odom_pose.isApprox(Pose2(5.0, 5.0, 0.0)));
  EXPECT_FALSE(interpolator.Pop(&out));
}

TEST(OdometryInterpolator, LatencyReachesBackAndBadStampsKeepTheEmbeddedPose) {
  OdometryInterpolationOptions options;
  options.laser_latency = 0.1;
  OdometryInterpolator interpolator(options);
  io::CarmenLaser out;
  interpolator.AddOdometry(Time::FromSeconds(1.0), Pose2(0.0, 0.0, 0.0));
  interpolator.AddOdometry(Time::FromSeconds(1.2), Pose2(0.2, 0.0, 0.0));
  // Stamped 1.25, taken at 1.15: between the first two ODOM lines.
  interpolator.AddScan(ScanAt(1.25, Pose2(0.2, 0.0, 0.0)));
  interpolator.AddOdometry(Time::FromSeconds(1.4), Pose2(0.4, 0.0, 0.0));
  ASSERT_TRUE(interpolator.Pop(&out));
  EXPECT_NEAR(out.odom_pose.x(), 0.15, 1e-9);
  // The next ODOM line goes back in time (intel): the embedded pose stays.
  interpolator.AddScan(ScanAt(1.5, Pose2(0.4, 0.0, 0.0)));
  interpolator.AddOdometry(Time::FromSeconds(1.3), Pose2(0.6, 0.0, 0.0));
  ASSERT_TRUE(interpolator.Pop(&out));
  EXPECT_NEAR(out.odom_pose.x(), 0.4, 1e-12);
  // At the end of the log a pending scan keeps its pose too.
  interpolator.AddScan(ScanAt(1.6, Pose2(0.6, 0.0, 0.0)));
  EXPECT_FALSE(interpolator.Pop(&out));
  interpolator.Flush();
  ASSERT_TRUE(interpolator.Pop(&out));
  EXPECT_NEAR(out.odom_pose.x(), 0.6, 1e-12);
}

TEST(OdometryInterpolator, OptionsValidate) {
  OdometryInterpolationOptions options;
  EXPECT_TRUE(options.Validate().ok());
  options.laser_latency = -0.1;
  EXPECT_FALSE(options.Validate().ok());
}

}  // namespace
}  // namespace semnav::slam
