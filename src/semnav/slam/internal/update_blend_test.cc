#include "semnav/slam/internal/update_blend.h"

#include <gtest/gtest.h>

#include <cmath>

namespace semnav::slam::internal {
namespace {

// The robot drives 1 m along x in 10 scans, its odometry reads 10 % long; the filter's updates at
// scans 0 and 10 are exact. Carried forward only, scan j would be 0.01 j m too far; blended by the
// odometry's motion fraction, every scan is exact (the scale error cancels).
TEST(UpdateBlend, AnOdometryScaleErrorBetweenExactUpdatesCancels) {
  std::vector<Pose2> odometry;
  for (int j = 0; j <= 12; ++j) odometry.emplace_back(0.11 * j, 0.0, 0.0);
  const std::vector<UpdatePose> updates = {{0, Pose2(0.0, 0.0, 0.0)}, {10, Pose2(1.0, 0.0, 0.0)}};
  const std::vector<Pose2> poses = BlendBetweenUpdates(odometry, updates);
  ASSERT_EQ(poses.size(), odometry.size());
  for (int j = 0; j <= 10; ++j) EXPECT_NEAR(poses[static_cast<std::size_t>(j)].x(), 0.1 * j, 1e-12) << j;
  // After the last update: carried forward by the odometry (0.11 m a scan).
  EXPECT_NEAR(poses[12].x(), 1.22, 1e-12);
  for (const Pose2& p : poses) EXPECT_NEAR(p.y(), 0.0, 1e-12);
}

// A turn on the spot (no translation): the heading error the next update corrects is spread over the
// turn in proportion to the odometry's rotation, and update scans keep the filter's own pose.
TEST(UpdateBlend, ATurnOnTheSpotIsBlendedByRotation) {
  const std::vector<Pose2> odometry = {Pose2(2.0, 1.0, 0.0), Pose2(2.0, 1.0, 0.1), Pose2(2.0, 1.0, 0.3),
                                       Pose2(2.0, 1.0, 0.4)};
  // The filter found the robot turned 0.5 rad, not 0.4 (odometry under-reads rotation by 20 %).
  const std::vector<UpdatePose> updates = {{0, Pose2(2.0, 1.0, 0.0)}, {3, Pose2(2.0, 1.0, 0.5)}};
  const std::vector<Pose2> poses = BlendBetweenUpdates(odometry, updates);
  EXPECT_NEAR(poses[0].theta(), 0.0, 1e-12);
  EXPECT_NEAR(poses[1].theta(), 0.125, 1e-12);
  EXPECT_NEAR(poses[2].theta(), 0.375, 1e-12);
  EXPECT_NEAR(poses[3].theta(), 0.5, 1e-12);
  EXPECT_NEAR(poses[2].x(), 2.0, 1e-12);
  EXPECT_NEAR(poses[2].y(), 1.0, 1e-12);
}

}  // namespace
}  // namespace semnav::slam::internal
