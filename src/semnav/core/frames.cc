#include "semnav/core/frames.h"

namespace semnav {

Eigen::Matrix3d R_body_optical() {
  Eigen::Matrix3d r;
  // Columns are the optical axes expressed in the body frame: x_opt = -y_body, y_opt = -z_body,
  // z_opt = +x_body.
  r << 0, 0, 1,
      -1, 0, 0,
      0, -1, 0;
  return r;
}

Pose3 CameraMountFromTilt(const Eigen::Vector3d& translation_robot, double tilt_down, double yaw) {
  const Eigen::Matrix3d R_robot_body = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                                        Eigen::AngleAxisd(tilt_down, Eigen::Vector3d::UnitY()))
                                           .toRotationMatrix();
  return Pose3(Eigen::Matrix3d(R_robot_body * R_body_optical()), translation_robot);
}

}  // namespace semnav
