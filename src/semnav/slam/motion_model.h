#pragma once

// Odometry motion model of Probabilistic Robotics (Thrun, Burgard, Fox 2005, §5.4, tables 5.5 and
// 5.6): the odometry increment between two odometry poses is decomposed into a first rotation, a
// translation and a second rotation, each perturbed by zero-mean noise whose variance is a mix of
// the four alpha parameters.

#include <random>

#include "semnav/core/error.h"
#include "semnav/core/pose2.h"
#include "semnav/slam/wheel_odometry.h"

namespace semnav::slam {

struct OdometryMotionModelOptions {
  double alpha1 = 0.1;   // rotation noise from rotation (rad^2 / rad^2)
  double alpha2 = 0.1;   // rotation noise from translation (rad^2 / m^2)
  double alpha3 = 0.1;   // translation noise from translation (m^2 / m^2)
  double alpha4 = 0.1;   // translation noise from rotation (m^2 / rad^2)
  // Floors of the standard deviations, so a still robot still gets a proper density.
  double min_translation_stddev = 1e-3;  // m
  double min_rotation_stddev = 1e-3;     // rad

  Status Validate() const;
};

// (delta_rot1, delta_trans, delta_rot2) of an odometry increment. Backward motion is represented by
// a negative translation with the rotations measured from the reversed heading, so that driving
// backwards does not look like two half turns.
struct RotTransRot {
  double rot1 = 0.0;
  double trans = 0.0;
  double rot2 = 0.0;
};
RotTransRot DecomposeOdometry(const Pose2& odom_prev, const Pose2& odom_curr);

class OdometryMotionModel {
 public:
  explicit OdometryMotionModel(const OdometryMotionModelOptions& options);

  // sample_motion_model_odometry (table 5.6): a pose drawn from p(x_t | u_t, x_{t-1}) with
  // u_t = (odom_prev, odom_curr).
  Pose2 Sample(const Pose2& pose_prev, const Pose2& odom_prev, const Pose2& odom_curr, std::mt19937_64& rng) const;
  // The same, with the odometry increment of seed 000 eq. 1-3 computed from encoder ticks.
  Pose2 Sample(const Pose2& pose_prev, const OdometryIncrement& ticks_increment, std::mt19937_64& rng) const;

  // motion_model_odometry (table 5.5): the density p(pose_curr | u_t, pose_prev).
  double Likelihood(const Pose2& pose_curr, const Pose2& pose_prev, const Pose2& odom_prev,
                    const Pose2& odom_curr) const;
  double Likelihood(const Pose2& pose_curr, const Pose2& pose_prev, const OdometryIncrement& ticks_increment) const;

  // Standard deviations of the three noise terms for an increment (used for the variances of both).
  RotTransRot StdDevs(const RotTransRot& u) const;

 private:
  OdometryMotionModelOptions options_;
};

}  // namespace semnav::slam
