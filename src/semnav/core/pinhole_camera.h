#pragma once

// Pinhole camera in the optical frame (z forward, x right, y down; REP-103 "_optical" frames), with
// optional radial-tangential ("plumb_bob": k1, k2, p1, p2, k3) distortion as in
// sensor_msgs/CameraInfo. Seed 003 eq. 5-11: u = fx X / Z + cx, v = fy Y / Z + cy, and with the depth
// Z known, X = (u - cx) Z / fx, Y = (v - cy) Z / fy.

#include <Eigen/Core>
#include <array>
#include <optional>

#include "semnav/core/error.h"

namespace semnav {

struct PinholeIntrinsics {
  int width = 0;
  int height = 0;
  double fx = 0.0;
  double fy = 0.0;
  double cx = 0.0;
  double cy = 0.0;
  // plumb_bob coefficients k1, k2, p1, p2, k3 (all zero: no distortion).
  std::array<double, 5> distortion{0.0, 0.0, 0.0, 0.0, 0.0};
};

class PinholeCamera {
 public:
  // Fails when the focal lengths are not positive or the image size is not positive.
  static Result<PinholeCamera> Create(const PinholeIntrinsics& intrinsics);

  const PinholeIntrinsics& intrinsics() const { return intrinsics_; }
  int width() const { return intrinsics_.width; }
  int height() const { return intrinsics_.height; }
  bool has_distortion() const;

  // Projects a point in the optical frame to a (distorted) pixel. nullopt when z <= 0.
  std::optional<Eigen::Vector2d> Project(const Eigen::Vector3d& point_optical) const;
  // Inverse of Project for a pixel and its depth (z, not ray length): seed 003 eq. 11 after
  // undistortion.
  Eigen::Vector3d BackProject(const Eigen::Vector2d& pixel, double depth) const;
  // Unit-length viewing ray through a pixel, in the optical frame.
  Eigen::Vector3d PixelRay(const Eigen::Vector2d& pixel) const;
  bool IsInImage(const Eigen::Vector2d& pixel, double margin = 0.0) const;

  // Normalised image coordinates (x/z, y/z) -> distorted normalised coordinates.
  Eigen::Vector2d Distort(const Eigen::Vector2d& normalized) const;
  // Inverse of Distort by fixed-point iteration (as OpenCV's undistortPoints does).
  Eigen::Vector2d Undistort(const Eigen::Vector2d& distorted) const;

 private:
  explicit PinholeCamera(const PinholeIntrinsics& intrinsics) : intrinsics_(intrinsics) {}
  PinholeIntrinsics intrinsics_;
};

}  // namespace semnav
