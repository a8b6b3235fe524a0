#include "semnav/slam/wheel_odometry.h"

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
