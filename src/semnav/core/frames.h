#pragma once

// Frame conventions (docs/ARCHITECTURE.md): REP-103 body frames (x forward, y left, z up), optical
// frames (z forward, x right, y down), REP-105 map -> odom -> base_link -> sensors.
//
// Seed 000 eq. 8-9 chain camera -> robot -> world with a tilt-only rotation and a yaw-only rotation.
// semnav keeps the chain as general SE3 (p_world = T_world_robot * T_robot_camera * p_camera) and
// offers the paper's parameterisation as a helper.

#include "semnav/core/pose3.h"

namespace semnav {

// Rotation taking optical-frame vectors (z forward, x right, y down) to the body convention of the
// same sensor (x forward, y left, z up).
Eigen::Matrix3d R_body_optical();

// T_robot_camera_optical for a camera at `translation_robot` (metres, base_link frame), looking along
// the robot's +x and pitched down by `tilt_down` radians (positive = looking at the floor; this is a
// positive REP-103 pitch about +y). The paper's eq. 8 R_cr is the same rotation written in a camera
// frame with x forward; `yaw` turns the camera about +z (0 = forward).
Pose3 CameraMountFromTilt(const Eigen::Vector3d& translation_robot, double tilt_down, double yaw = 0.0);

// Seed 000 eq. 9: the planar robot pose as an SE3 T_world_robot (rotation beta about z, z = 0).
inline Pose3 WorldFromRobot(const Pose2& T_world_robot) { return Pose3::FromPose2(T_world_robot); }

// Seed 000 eq. 8-9 in one step: a point in the camera optical frame to the world frame.
inline Eigen::Vector3d CameraPointToWorld(const Pose2& T_world_robot, const Pose3& T_robot_camera,
                                          const Eigen::Vector3d& p_camera) {
  return WorldFromRobot(T_world_robot) * (T_robot_camera * p_camera);
}

}  // namespace semnav
