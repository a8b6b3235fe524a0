#include "semnav/core/pose3.h"

#include <cmath>
#include <ostream>

namespace semnav {

Pose3 Pose3::FromPose2(const Pose2& pose, double z) {
  return Pose3(Eigen::Quaterniond(Eigen::AngleAxisd(pose.theta(), Eigen::Vector3d::UnitZ())),
               Eigen::Vector3d(pose.x(), pose.y(), z));
}

Pose3 Pose3::FromXyzRpy(double x, double y, double z, double roll, double pitch, double yaw) {
  const Eigen::Quaterniond q = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX());
  return Pose3(q, Eigen::Vector3d(x, y, z));
}

Pose3 Pose3::FromMatrix(const Eigen::Matrix4d& matrix) {
  return Pose3(Eigen::Matrix3d(matrix.topLeftCorner<3, 3>()), Eigen::Vector3d(matrix.topRightCorner<3, 1>()));
}

Eigen::Matrix4d Pose3::ToMatrix() const {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = rotationMatrix();
  m.topRightCorner<3, 1>() = translation_;
  return m;
}

double Pose3::yaw() const {
  const Eigen::Vector3d x_axis = rotation_ * Eigen::Vector3d::UnitX();
  return std::atan2(x_axis.y(), x_axis.x());
}

Pose2 Pose3::ToPose2() const { return Pose2(translation_.x(), translation_.y(), yaw()); }

Pose3 Pose3::operator*(const Pose3& other) const {
  return Pose3(rotation_ * other.rotation_, rotation_ * other.translation_ + translation_);
}

Pose3 Pose3::inverse() const {
  const Eigen::Quaterniond inv = rotation_.conjugate();
  return Pose3(inv, -(inv * translation_));
}

Pose3 Pose3::Interpolate(const Pose3& a, const Pose3& b, double t) {
  return Pose3(a.rotation_.slerp(t, b.rotation_), (1.0 - t) * a.translation_ + t * b.translation_);
}

bool Pose3::isApprox(const Pose3& other, double tolerance) const {
  return (translation_ - other.translation_).norm() <= tolerance &&
         rotation_.angularDistance(other.rotation_) <= tolerance;
}

std::ostream& operator<<(std::ostream& os, const Pose3& pose) {
  const auto& t = pose.translation();
  const auto& q = pose.rotation();
  return os << "Pose3(t=[" << t.x() << ", " << t.y() << ", " << t.z() << "], q=[" << q.x() << ", " << q.y()
            << ", " << q.z() << ", " << q.w() << "])";
}

}  // namespace semnav
