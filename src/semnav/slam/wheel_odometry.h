#pragma once

// Wheel odometry from encoder ticks, seed 000 §2.1 eq. 1-4.

#include <optional>

#include "semnav/core/error.h"
#include "semnav/core/pose2.h"
#include "semnav/messages/odometry.h"

namespace semnav::slam {

struct WheelOdometryOptions {
  double encoder_resolution = 1024.0;  // P: pulses per motor revolution
  double gear_ratio = 1.0;             // eta: motor revolutions per wheel revolution (reducer ratio)
  double wheel_diameter = 0.15;        // D, metres
  double wheel_base = 0.40;            // W: axle length between the two wheels, metres

  // Fails (naming the field) on a non-positive or non-finite value.
  Status Validate() const;
  // delta of eq. 1: wheel travel per encoder pulse, pi D / (eta P), metres.
  double MetresPerTick() const;
};

// The pose increment of one sampling interval from the two encoders' increments.
struct OdometryIncrement {
  double delta_distance = 0.0;  // Delta D of eq. 3, metres
  double delta_theta = 0.0;     // Delta theta of eq. 3, radians
};

// Eq. 1-3: delta_n / delta_m are the left / right encoder increments.
OdometryIncrement IncrementFromTicks(const WheelOdometryOptions& options, double delta_left_ticks,
                                     double delta_right_ticks);

// Eq. 4 exactly as the paper writes it: the position moves along theta_t + Delta theta (the heading at
// the end of the interval), then the heading advances by Delta theta.
Pose2 ApplyIncrement(const Pose2& pose, const OdometryIncrement& increment);

// Integrates cumulative encoder counts (msg::WheelTicks) into T_odom_base_link. The first message only
// sets the reference counts.
class WheelOdometry {
 public:
  explicit WheelOdometry(const WheelOdometryOptions& options, const Pose2& start = Pose2::Identity());

  // Consumes one tick message and returns the pose after it.
  const Pose2& Update(const msg::WheelTicks& ticks);
  const Pose2& pose() const { return pose_; }

 private:
  WheelOdometryOptions options_;
  Pose2 pose_;
  std::optional<msg::WheelTicks> last_;
};

}  // namespace semnav::slam
