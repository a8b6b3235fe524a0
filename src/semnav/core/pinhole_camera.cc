#include "semnav/core/pinhole_camera.h"

#include <cmath>

namespace semnav {

Result<PinholeCamera> PinholeCamera::Create(const PinholeIntrinsics& intrinsics) {
  if (!(intrinsics.fx > 0.0) || !(intrinsics.fy > 0.0)) {
    return MakeError(ErrorCode::kInvalidArgument, "focal lengths fx, fy must be > 0").WithField("fx/fy");
  }
  if (intrinsics.width <= 0 || intrinsics.height <= 0) {
    return MakeError(ErrorCode::kInvalidArgument, "image width and height must be > 0").WithField("width/height");
  }
  for (double c : intrinsics.distortion) {
    if (!std::isfinite(c)) {
      return MakeError(ErrorCode::kInvalidArgument, "distortion coefficients must be finite").WithField("D");
    }
  }
  return PinholeCamera(intrinsics);
}

bool PinholeCamera::has_distortion() const {
  for (double c : intrinsics_.distortion) {
    if (c != 0.0) return true;
  }
  return false;
}

Eigen::Vector2d PinholeCamera::Distort(const Eigen::Vector2d& p) const {
  const auto& [k1, k2, p1, p2, k3] = intrinsics_.distortion;
  const double x = p.x();
  const double y = p.y();
  const double r2 = x * x + y * y;
  const double radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3));
  return {x * radial + 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x),
          y * radial + p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y};
}

Eigen::Vector2d PinholeCamera::Undistort(const Eigen::Vector2d& distorted) const {
  if (!has_distortion()) return distorted;
  const auto& [k1, k2, p1, p2, k3] = intrinsics_.distortion;
  Eigen::Vector2d p = distorted;
  for (int iteration = 0; iteration < 20; ++iteration) {
    const double r2 = p.squaredNorm();
    const double radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3));
    const double dx = 2.0 * p1 * p.x() * p.y() + p2 * (r2 + 2.0 * p.x() * p.x());
    const double dy = p1 * (r2 + 2.0 * p.y() * p.y()) + 2.0 * p2 * p.x() * p.y();
    const Eigen::Vector2d next((distorted.x() - dx) / radial, (distorted.y() - dy) / radial);
    if ((next - p).squaredNorm() < 1e-24) return next;
    p = next;
  }
  return p;
}

std::optional<Eigen::Vector2d> PinholeCamera::Project(const Eigen::Vector3d& point) const {
  if (!(point.z() > 0.0)) return std::nullopt;
  const Eigen::Vector2d normalized = Distort(Eigen::Vector2d(point.x() / point.z(), point.y() / point.z()));
  return Eigen::Vector2d(intrinsics_.fx * normalized.x() + intrinsics_.cx,
                         intrinsics_.fy * normalized.y() + intrinsics_.cy);
}

Eigen::Vector3d PinholeCamera::BackProject(const Eigen::Vector2d& pixel, double depth) const {
  const Eigen::Vector2d distorted((pixel.x() - intrinsics_.cx) / intrinsics_.fx,
                                  (pixel.y() - intrinsics_.cy) / intrinsics_.fy);
  const Eigen::Vector2d normalized = Undistort(distorted);
  return {normalized.x() * depth, normalized.y() * depth, depth};
}

Eigen::Vector3d PinholeCamera::PixelRay(const Eigen::Vector2d& pixel) const {
  return BackProject(pixel, 1.0).normalized();
}

bool PinholeCamera::IsInImage(const Eigen::Vector2d& pixel, double margin) const {
  return pixel.x() >= margin && pixel.y() >= margin && pixel.x() <= intrinsics_.width - margin &&
         pixel.y() <= intrinsics_.height - margin;
}

}  // namespace semnav
