#include "semnav/projection/observation.h"

#include <Eigen/Geometry>

namespace semnav::projection {

double AngularSpeed(const Pose3& before, const Pose3& after, double dt) {
  if (!(dt > 0.0)) return 0.0;
  const Eigen::AngleAxisd relative(before.rotation().conjugate() * after.rotation());
  return std::abs(relative.angle()) / dt;
}

Eigen::Matrix3d BackProjectionCovariance(const PinholeIntrinsics& intrinsics, const Eigen::Vector2d& pixel,
                                         double depth, double sigma_px, double sigma_z) {
  Eigen::Matrix3d J = Eigen::Matrix3d::Zero();
  J(0, 0) = depth / intrinsics.fx;
  J(0, 2) = (pixel.x() - intrinsics.cx) / intrinsics.fx;
  J(1, 1) = depth / intrinsics.fy;
  J(1, 2) = (pixel.y() - intrinsics.cy) / intrinsics.fy;
  J(2, 2) = 1.0;
  const Eigen::Vector3d variances(sigma_px * sigma_px, sigma_px * sigma_px, sigma_z * sigma_z);
  return J * variances.asDiagonal() * J.transpose();
}

}  // namespace semnav::projection
