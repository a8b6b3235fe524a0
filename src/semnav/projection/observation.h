#pragma once

// What every projector produces: one detection placed in the world frame, with the uncertainty the
// fusion needs for gated Mahalanobis association (objects/). Frames: `position` is in the world
// (map) frame, p_world = T_world_robot * T_robot_camera * p_camera (seed 000 eq. 8-9).

#include <Eigen/Core>
#include <optional>
#include <string>

#include "semnav/core/grid_index.h"
#include "semnav/core/pinhole_camera.h"
#include "semnav/core/pose3.h"
#include "semnav/messages/image.h"

namespace semnav::projection {

// Where the camera was when a frame was taken: the seed 000 eq. 8-9 chain.
struct CameraView {
  PinholeCamera camera;
  Pose3 T_world_robot;   // eq. 9 (a planar robot pose lifted to SE3, or a full 6-DoF pose)
  Pose3 T_robot_camera;  // eq. 8 (camera mount, optical frame)
  // rad/s: how fast the camera rotated when the frame was taken (wheel odometry, a gyro, or the
  // camera trajectory; AngularSpeed below). Motion blur grows with it (seed 002 section 3.3: the false
  // positive clusters come from frames taken while turning). 0 = still or unknown.
  double angular_speed = 0.0;
  Pose3 T_world_camera() const { return T_world_robot * T_robot_camera; }
};

// Mean rotation rate between two poses of one body taken `dt` seconds apart: the angle of the
// relative rotation / dt (rad/s); 0 when dt <= 0.
double AngularSpeed(const Pose3& before, const Pose3& after, double dt);

struct ObjectObservation {
  std::string class_name;
  int class_id = -1;
  double score = 0.0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();      // world frame, metres
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();  // of `position`, m^2
  // Extent of the object along its own axes (x along `yaw`), metres, when the projector measures it
  // (box point cloud); otherwise zero.
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  double yaw = 0.0;
  bool has_extent = false;
  // Covariance of the projector's gross-error mode, zero when it has none: the floor ray's box bottom
  // off the floor contact (seed 002's second false-positive cluster) moves the point far along the
  // ray, far outside `covariance`. Fusion uses it to recognise such a view of an object it already
  // knows well instead of starting a second object there.
  Eigen::Matrix3d gross_covariance = Eigen::Matrix3d::Zero();
};

// Seed 000 eq. 10: the grid cell of an observation (floor, see core/grid_index.h).
inline CellIndex ObservationCell(const ObjectObservation& observation, const Eigen::Vector2d& grid_origin,
                                 double resolution) {
  return CellIndexFromWorld(observation.position.head<2>(), grid_origin, resolution);
}

// Propagates a covariance given in the camera optical frame to the world frame: R C R^T.
inline Eigen::Matrix3d CovarianceToWorld(const Pose3& T_world_camera, const Eigen::Matrix3d& covariance_camera) {
  const Eigen::Matrix3d R = T_world_camera.rotationMatrix();
  return R * covariance_camera * R.transpose();
}

// Covariance of a back-projected point X = (u - cx) z / fx, Y = (v - cy) z / fy, Z = z (seed 003
// eq. 11) from independent pixel noise sigma_px (both axes) and depth noise sigma_z, to first order:
// C = J diag(sigma_px^2, sigma_px^2, sigma_z^2) J^T with J = d(X, Y, Z) / d(u, v, z).
Eigen::Matrix3d BackProjectionCovariance(const PinholeIntrinsics& intrinsics, const Eigen::Vector2d& pixel,
                                         double depth, double sigma_px, double sigma_z);

}  // namespace semnav::projection
