#include "semnav/slam/motion_model.h"

#include <gtest/gtest.h>

#include <cmath>

namespace semnav::slam {
namespace {

TEST(OdometryMotionModel, DecomposesForwardAndBackwardMotion) {
  const RotTransRot f = DecomposeOdometry(Pose2(1, 1, kPi / 2), Pose2(1, 2, kPi));
  EXPECT_NEAR(f.rot1, 0.0, 1e-12);
  EXPECT_NEAR(f.trans, 1.0, 1e-12);
  EXPECT_NEAR(f.rot2, kPi / 2, 1e-12);
  const RotTransRot b = DecomposeOdometry(Pose2(0, 0, 0), Pose2(-0.5, 0, 0));
  EXPECT_NEAR(b.rot1, 0.0, 1e-12);
  EXPECT_NEAR(b.trans, -0.5, 1e-12);
  EXPECT_NEAR(b.rot2, 0.0, 1e-12);
}

TEST(OdometryMotionModel, SamplesHaveTheOdometryMeanAndPredictedSpread) {
  OdometryMotionModelOptions o;
  o.alpha1 = 0.0;
  o.alpha2 = 0.0;
  o.alpha3 = 0.01;  // translation stddev = 0.1 * trans
  o.alpha4 = 0.0;
  const OdometryMotionModel model(o);
  std::mt19937_64 rng(42);
  const Pose2 start(2.0, -1.0, kPi / 2);
  double sum = 0.0, sum2 = 0.0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const Pose2 p = model.Sample(start, Pose2(0, 0, 0), Pose2(1.0, 0, 0), rng);
    EXPECT_NEAR(p.x(), 2.0, 1e-2);  // rotations are (nearly) noise-free: moves along +y
    sum += p.y() + 1.0;
    sum2 += (p.y() + 1.0) * (p.y() + 1.0);
  }
  const double mean = sum / n;
  EXPECT_NEAR(mean, 1.0, 0.005);
  EXPECT_NEAR(std::sqrt(sum2 / n - mean * mean), 0.1, 0.005);
}

TEST(OdometryMotionModel, LikelihoodPeaksAtTheOdometryPose) {
  const OdometryMotionModel model(OdometryMotionModelOptions{});
  const Pose2 prev(0, 0, 0);
  const Pose2 odom_prev(5, 5, 1.0), odom_curr = odom_prev * Pose2(0.5, 0.1, 0.2);
  const Pose2 best = prev * odom_prev.between(odom_curr);
  const double peak = model.Likelihood(best, prev, odom_prev, odom_curr);
  EXPECT_GT(peak, model.Likelihood(best * Pose2(0.05, 0, 0), prev, odom_prev, odom_curr));
  EXPECT_GT(peak, model.Likelihood(best * Pose2(0, 0, 0.05), prev, odom_prev, odom_curr));
}

TEST(OdometryMotionModel, TicksAndPosesGiveTheSameModel) {
  WheelOdometryOptions w;
  const OdometryIncrement inc = IncrementFromTicks(w, 800, 900);
  const OdometryMotionModel model(OdometryMotionModelOptions{});
  std::mt19937_64 a(3), b(3);
  const Pose2 start(1, 2, 0.3);
  const Pose2 by_ticks = model.Sample(start, inc, a);
  const Pose2 by_poses = model.Sample(start, Pose2(), ApplyIncrement(Pose2(), inc), b);
  EXPECT_TRUE(by_ticks.isApprox(by_poses, 1e-12));
}

}  // namespace
}  // namespace semnav::slam
