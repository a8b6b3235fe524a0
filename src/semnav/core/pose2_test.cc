#include "semnav/core/pose2.h"

#include <gtest/gtest.h>

#include <random>

namespace semnav {
namespace {

TEST(Pose2, WrapAngleIntoHalfOpenRange) {
  EXPECT_NEAR(WrapAngle(3.0 * kPi / 2.0), -kPi / 2.0, 1e-12);
  EXPECT_NEAR(WrapAngle(-3.0 * kPi / 2.0), kPi / 2.0, 1e-12);
  EXPECT_NEAR(WrapAngle(kPi), -kPi, 1e-12);
  EXPECT_NEAR(WrapAngle(0.25), 0.25, 1e-15);
  EXPECT_NEAR(WrapAngle(0.25 + 20.0 * kPi), 0.25, 1e-9);
}

TEST(Pose2, ComposeHandComputed) {
  const Pose2 T_world_robot(1.0, 2.0, kPi / 2.0);
  const Pose2 T_robot_laser(0.5, 0.0, 0.0);
  const Pose2 T_world_laser = T_world_robot * T_robot_laser;
  EXPECT_TRUE(T_world_laser.isApprox(Pose2(1.0, 2.5, kPi / 2.0)));
  const Eigen::Vector2d p_world = T_world_robot * Eigen::Vector2d(1.0, 0.0);
  EXPECT_NEAR(p_world.x(), 1.0, 1e-12);
  EXPECT_NEAR(p_world.y(), 3.0, 1e-12);
}

TEST(Pose2, GroupIdentitiesOnRandomPoses) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-5.0, 5.0);
  for (int i = 0; i < 200; ++i) {
    const Pose2 a(u(rng), u(rng), u(rng));
    const Pose2 b(u(rng), u(rng), u(rng));
    const Pose2 c(u(rng), u(rng), u(rng));
    EXPECT_TRUE((a * a.inverse()).isApprox(Pose2::Identity(), 1e-9));
    EXPECT_TRUE(((a * b) * c).isApprox(a * (b * c), 1e-9));
    EXPECT_TRUE((a * a.between(b)).isApprox(b, 1e-9));
    EXPECT_TRUE((a.ToMatrix() * b.ToMatrix()).isApprox((a * b).ToMatrix(), 1e-9));
    const Eigen::Vector2d p(u(rng), u(rng));
    EXPECT_TRUE((a.inverse() * (a * p)).isApprox(p, 1e-9));
  }
}

TEST(Pose2, InterpolateTakesShortestArc) {
  const Pose2 a(0.0, 0.0, kPi - 0.1);
  const Pose2 b(2.0, 4.0, -kPi + 0.1);
  const Pose2 mid = Pose2::Interpolate(a, b, 0.5);
  EXPECT_NEAR(mid.x(), 1.0, 1e-12);
  EXPECT_NEAR(mid.y(), 2.0, 1e-12);
  EXPECT_NEAR(std::abs(mid.theta()), kPi, 1e-9);
  EXPECT_TRUE(Pose2::Interpolate(a, b, 0.0).isApprox(a));
  EXPECT_TRUE(Pose2::Interpolate(a, b, 1.0).isApprox(b));
}

}  // namespace
}  // namespace semnav
