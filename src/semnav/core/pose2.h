#pragma once

// SE(2) rigid transform. A Pose2 named T_a_b maps points from frame b into frame a:
//   p_a = T_a_b * p_b = R(theta) p_b + t,   T_a_b * T_b_c = T_a_c.

#include <Eigen/Core>
#include <cmath>
#include <iosfwd>

#include "semnav/core/angle.h"

namespace semnav {

class Pose2 {
 public:
  Pose2() = default;
  Pose2(double x, double y, double theta) : x_(x), y_(y), theta_(WrapAngle(theta)) {}
  Pose2(const Eigen::Vector2d& translation, double theta) : Pose2(translation.x(), translation.y(), theta) {}

  static Pose2 Identity() { return Pose2(); }

  double x() const { return x_; }
  double y() const { return y_; }
  double theta() const { return theta_; }
  Eigen::Vector2d translation() const { return {x_, y_}; }
  Eigen::Matrix2d rotation() const;
  // Homogeneous 3x3 matrix [R t; 0 1].
  Eigen::Matrix3d ToMatrix() const;

  // Composition: (T_a_b * T_b_c) = T_a_c.
  Pose2 operator*(const Pose2& other) const;
  Pose2& operator*=(const Pose2& other) { return *this = *this * other; }
  // Applies the transform to a point: p_a = T_a_b * p_b.
  Eigen::Vector2d operator*(const Eigen::Vector2d& point) const;
  // T_b_a from T_a_b.
  Pose2 inverse() const;
  // The relative transform this^-1 * other (pose of `other` expressed in this frame).
  Pose2 between(const Pose2& other) const { return inverse() * other; }

  // Geodesic-free linear interpolation of translation with shortest-arc angle: t in [0, 1].
  static Pose2 Interpolate(const Pose2& a, const Pose2& b, double t);

  bool isApprox(const Pose2& other, double tolerance = 1e-9) const;

 private:
  double x_ = 0.0;
  double y_ = 0.0;
  double theta_ = 0.0;
};

std::ostream& operator<<(std::ostream& os, const Pose2& pose);

}  // namespace semnav
