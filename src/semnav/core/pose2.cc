#include "semnav/core/pose2.h"

#include <ostream>

namespace semnav {

Eigen::Matrix2d Pose2::rotation() const {
  const double c = std::cos(theta_);
  const double s = std::sin(theta_);
  Eigen::Matrix2d r;
  r << c, -s, s, c;
  return r;
}

Eigen::Matrix3d Pose2::ToMatrix() const {
  Eigen::Matrix3d m = Eigen::Matrix3d::Identity();
  m.topLeftCorner<2, 2>() = rotation();
  m(0, 2) = x_;
  m(1, 2) = y_;
  return m;
}

Pose2 Pose2::operator*(const Pose2& other) const {
  const double c = std::cos(theta_);
  const double s = std::sin(theta_);
  return Pose2(x_ + c * other.x_ - s * other.y_, y_ + s * other.x_ + c * other.y_, theta_ + other.theta_);
}

Eigen::Vector2d Pose2::operator*(const Eigen::Vector2d& point) const {
  const double c = std::cos(theta_);
  const double s = std::sin(theta_);
  return {x_ + c * point.x() - s * point.y(), y_ + s * point.x() + c * point.y()};
}

Pose2 Pose2::inverse() const {
  const double c = std::cos(theta_);
  const double s = std::sin(theta_);
  return Pose2(-c * x_ - s * y_, s * x_ - c * y_, -theta_);
}

Pose2 Pose2::Interpolate(const Pose2& a, const Pose2& b, double t) {
  const double dtheta = WrapAngle(b.theta_ - a.theta_);
  return Pose2(a.x_ + t * (b.x_ - a.x_), a.y_ + t * (b.y_ - a.y_), a.theta_ + t * dtheta);
}

bool Pose2::isApprox(const Pose2& other, double tolerance) const {
  return std::abs(x_ - other.x_) <= tolerance && std::abs(y_ - other.y_) <= tolerance &&
         std::abs(WrapAngle(theta_ - other.theta_)) <= tolerance;
}

std::ostream& operator<<(std::ostream& os, const Pose2& pose) {
  return os << "Pose2(x=" << pose.x() << ", y=" << pose.y() << ", theta=" << pose.theta() << ")";
}

}  // namespace semnav
