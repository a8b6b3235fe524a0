#include "semnav/slam/wheel_odometry.h"

#include <cmath>
#include <string>

namespace semnav::slam {

Status WheelOdometryOptions::Validate() const {
  const auto check = [](double value, const char* name) -> Status {
    if (!std::isfinite(value) || value <= 0.0) {
      return MakeError(ErrorCode::kInvalidArgument, "must be a positive number, got " + std::to_string(value))
          .WithField(name);
    }
    return Status::Ok();
  };
  for (const auto& [value, name] : {std::pair{encoder_resolution, "encoder_resolution"},
                                    std::pair{gear_ratio, "gear_ratio"}, std::pair{wheel_diameter, "wheel_diameter"},
                                    std::pair{wheel_base, "wheel_base"}}) {
    if (Status s = check(value, name); !s.ok()) return s;
  }
  return Status::Ok();
}

double WheelOdometryOptions::MetresPerTick() const { return kPi * wheel_diameter / (gear_ratio * encoder_resolution); }

OdometryIncrement IncrementFromTicks(const WheelOdometryOptions& options, double delta_left_ticks,
                                     double delta_right_ticks) {
  const double delta = options.MetresPerTick();      // eq. 1
  const double left = delta * delta_left_ticks;       // eq. 2, Delta Y_odom_left
  const double right = delta * delta_right_ticks;     // eq. 2, Delta Y_odom_right
  OdometryIncrement increment;
  increment.delta_distance = 0.5 * (left + right);               // eq. 3
  increment.delta_theta = (right - left) / options.wheel_base;   // eq. 3
  return increment;
}

Pose2 ApplyIncrement(const Pose2& pose, const OdometryIncrement& increment) {
  // Eq. 4: x_{t+1} = x_t + Delta D cos(theta_t + Delta theta), likewise y; theta_{t+1} = theta_t + Delta theta.
  const double heading = pose.theta() + increment.delta_theta;
  return Pose2(pose.x() + increment.delta_distance * std::cos(heading),
               pose.y() + increment.delta_distance * std::sin(heading), heading);
}

WheelOdometry::WheelOdometry(const WheelOdometryOptions& options, const Pose2& start)
    : options_(options), pose_(start) {
  options_.Validate().ThrowIfError();
}

const Pose2& WheelOdometry::Update(const msg::WheelTicks& ticks) {
  if (last_) {
    const auto increment = IncrementFromTicks(options_, static_cast<double>(ticks.left - last_->left),
                                              static_cast<double>(ticks.right - last_->right));
    pose_ = ApplyIncrement(pose_, increment);
  }
  last_ = ticks;
  return pose_;
}

}  // namespace semnav::slam
