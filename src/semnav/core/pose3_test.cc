#include "semnav/core/pose3.h"

#include <gtest/gtest.h>

#include <random>

#include "semnav/core/frames.h"

namespace semnav {
namespace {

Pose3 RandomPose(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  return Pose3::FromXyzRpy(u(rng), u(rng), u(rng), u(rng), u(rng) / 2.0, u(rng));
}

TEST(Pose3, GroupIdentitiesOnRandomPoses) {
  std::mt19937 rng(11);
  for (int i = 0; i < 200; ++i) {
    const Pose3 a = RandomPose(rng);
    const Pose3 b = RandomPose(rng);
    const Pose3 c = RandomPose(rng);
    EXPECT_TRUE((a * a.inverse()).isApprox(Pose3::Identity(), 1e-9));
    EXPECT_TRUE(((a * b) * c).isApprox(a * (b * c), 1e-9));
    EXPECT_TRUE((a * a.between(b)).isApprox(b, 1e-9));
    EXPECT_TRUE((a.ToMatrix() * b.ToMatrix()).isApprox((a * b).ToMatrix(), 1e-9));
    EXPECT_TRUE(Pose3::FromMatrix(a.ToMatrix()).isApprox(a, 1e-9));
  }
}

TEST(Pose3, Pose2RoundTripAndYaw) {
  const Pose2 planar(1.5, -2.0, 2.5);
  const Pose3 lifted = Pose3::FromPose2(planar, 0.3);
  EXPECT_NEAR(lifted.yaw(), 2.5, 1e-12);
  EXPECT_TRUE(lifted.ToPose2().isApprox(planar, 1e-12));
  EXPECT_NEAR(lifted.translation().z(), 0.3, 1e-15);
}

TEST(Pose3, InterpolateEndsAndMidpoint) {
  const Pose3 a = Pose3::FromXyzRpy(0, 0, 0, 0, 0, 0);
  const Pose3 b = Pose3::FromXyzRpy(2, 0, 0, 0, 0, kPi / 2.0);
  const Pose3 mid = Pose3::Interpolate(a, b, 0.5);
  EXPECT_NEAR(mid.translation().x(), 1.0, 1e-12);
  EXPECT_NEAR(mid.yaw(), kPi / 4.0, 1e-12);
  EXPECT_TRUE(Pose3::Interpolate(a, b, 1.0).isApprox(b, 1e-12));
}

TEST(Frames, OpticalAxesInBodyFrame) {
  // A camera at 0.3 m height looking straight ahead: its optical z is the robot's +x, its optical x
  // is the robot's -y (right), its optical y is down.
  const Pose3 T_robot_camera = CameraMountFromTilt({0.1, 0.0, 0.3}, 0.0);
  EXPECT_TRUE((T_robot_camera * Eigen::Vector3d(0, 0, 1)).isApprox(Eigen::Vector3d(1.1, 0, 0.3), 1e-12));
  EXPECT_TRUE((T_robot_camera * Eigen::Vector3d(1, 0, 0)).isApprox(Eigen::Vector3d(0.1, -1, 0.3), 1e-12));
  EXPECT_TRUE((T_robot_camera * Eigen::Vector3d(0, 1, 0)).isApprox(Eigen::Vector3d(0.1, 0, -0.7), 1e-12));
}

TEST(Frames, TiltedCameraSeesFloorAtHandComputedDistance) {
  // Camera 1 m above the floor pitched down 45 deg: its optical axis meets the floor 1 m ahead.
  const Pose3 T_robot_camera = CameraMountFromTilt({0.0, 0.0, 1.0}, kPi / 4.0);
  const Eigen::Vector3d p_robot = T_robot_camera * Eigen::Vector3d(0, 0, std::sqrt(2.0));
  EXPECT_TRUE(p_robot.isApprox(Eigen::Vector3d(1.0, 0.0, 0.0), 1e-12));
  // And through the world pose (eq. 9): robot at (2, 3) facing +y.
  const Eigen::Vector3d p_world =
      CameraPointToWorld(Pose2(2.0, 3.0, kPi / 2.0), T_robot_camera, Eigen::Vector3d(0, 0, std::sqrt(2.0)));
  EXPECT_NEAR(p_world.x(), 2.0, 1e-12);
  EXPECT_NEAR(p_world.y(), 4.0, 1e-12);
  EXPECT_NEAR(p_world.z(), 0.0, 1e-12);
}

}  // namespace
}  // namespace semnav
