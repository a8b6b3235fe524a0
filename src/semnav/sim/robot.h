#pragma once

// The simulated differential-drive robot: a turn-then-drive waypoint follower, exact ground-truth
// motion, and wheel encoders whose counts carry the errors real odometry has (seed 000 eq. 1-4 are
// applied to them by slam::WheelOdometry): wheel diameters that differ from the nominal D (a systematic
// drift in distance and heading), an effective axle length other than W (rotation drift), and
// random slip that grows while turning.

#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <vector>

#include "semnav/core/error.h"
#include "semnav/core/pose2.h"
#include "semnav/sim/world.h"
#include "semnav/slam/wheel_odometry.h"

namespace semnav::sim {

struct EncoderErrorOptions {
  double left_diameter_bias = 0.001;   // true left wheel diameter = D (1 + bias)
  double right_diameter_bias = -0.0005;
  double axle_bias = 0.01;             // effective axle length = W (1 + bias)
  double slip_sigma = 0.003;           // random-walk wheel-travel error, m per sqrt(m) travelled
  double turn_slip_sigma = 0.02;       // extra slip on rotation, fraction of the wheel travel, while turning
  Status Validate() const;
};

struct FollowerOptions {
  double waypoint_tolerance = 0.12;    // m: waypoint reached
  double turn_in_place_angle = 0.3;    // rad: heading error above which the robot turns on the spot
  double heading_gain = 2.5;           // rad/s per rad of heading error
  double turn_in_place_speed = 0.5;    // rad/s cap while turning on the spot (above the detector's blur threshold)
  double slow_down_distance = 0.6;     // m: linear speed ramps down before a waypoint
  Status Validate() const;
};

// Velocity command / state.
struct Twist {
  double v = 0.0;  // m/s
  double w = 0.0;  // rad/s
};

class RouteFollower {
 public:
  RouteFollower(const RobotSpec& robot, const FollowerOptions& options, std::vector<Eigen::Vector2d> route);
  // Accel-limited velocity for the next step of `dt` seconds from `pose` and the current `twist`.
  Twist Step(const Pose2& pose, const Twist& current, double dt);
  bool done() const { return next_ >= route_.size(); }
  std::size_t next_waypoint() const { return next_; }

 private:
  RobotSpec robot_;
  FollowerOptions options_;
  std::vector<Eigen::Vector2d> route_;
  std::size_t next_ = 1;
};

// Exact planar motion for a constant twist over dt (arc, or straight line when w ~ 0).
Pose2 IntegrateTwist(const Pose2& pose, const Twist& twist, double dt);

class WheelEncoders {
 public:
  WheelEncoders(const RobotSpec& robot, const EncoderErrorOptions& options);
  // The wheels turn so that the robot moves with `twist` for dt; `rng` draws slip.
  void Advance(const Twist& twist, double dt, std::mt19937_64& rng);
  std::int64_t left() const;
  std::int64_t right() const;

 private:
  RobotSpec robot_;
  EncoderErrorOptions options_;
  double left_counts_ = 0.0;   // fractional motor counts; reported counts are floor()
  double right_counts_ = 0.0;
};

// Options of slam::WheelOdometry (seed 000 eq. 1-4) for the robot's nominal D, W, P and eta.
slam::WheelOdometryOptions NominalOdometry(const RobotSpec& robot);

}  // namespace semnav::sim
