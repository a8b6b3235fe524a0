#pragma once

// SE(3) rigid transform, unit quaternion + translation. Named T_a_b: p_a = T_a_b * p_b.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <iosfwd>

#include "semnav/core/pose2.h"

namespace semnav {

class Pose3 {
 public:
  Pose3() = default;
  Pose3(const Eigen::Quaterniond& rotation, const Eigen::Vector3d& translation)
      : rotation_(rotation.normalized()), translation_(translation) {}
  Pose3(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& translation)
      : Pose3(Eigen::Quaterniond(rotation), translation) {}
  static Pose3 Identity() { return Pose3(); }
  // A planar pose lifted to 3D: rotation about +z by theta, z = 0.
  static Pose3 FromPose2(const Pose2& pose, double z = 0.0);
  // Roll-pitch-yaw (applied as R = Rz(yaw) Ry(pitch) Rx(roll), the ROS/URDF convention).
  static Pose3 FromXyzRpy(double x, double y, double z, double roll, double pitch, double yaw);
  static Pose3 FromMatrix(const Eigen::Matrix4d& matrix);

  const Eigen::Quaterniond& rotation() const { return rotation_; }
  const Eigen::Vector3d& translation() const { return translation_; }
  Eigen::Matrix3d rotationMatrix() const { return rotation_.toRotationMatrix(); }
  Eigen::Matrix4d ToMatrix() const;
  // Yaw of the rotation about +z (atan2 of the rotated x axis).
  double yaw() const;
  // Drops z, roll and pitch: the ground-plane projection used for 2D maps.
  Pose2 ToPose2() const;

  Pose3 operator*(const Pose3& other) const;
  Eigen::Vector3d operator*(const Eigen::Vector3d& point) const { return rotation_ * point + translation_; }
  Pose3 inverse() const;
  Pose3 between(const Pose3& other) const { return inverse() * other; }

  // Slerp on rotation, linear on translation: t in [0, 1].
  static Pose3 Interpolate(const Pose3& a, const Pose3& b, double t);

  bool isApprox(const Pose3& other, double tolerance = 1e-9) const;

 private:
  Eigen::Quaterniond rotation_ = Eigen::Quaterniond::Identity();
  Eigen::Vector3d translation_ = Eigen::Vector3d::Zero();
};

std::ostream& operator<<(std::ostream& os, const Pose3& pose);

}  // namespace semnav
