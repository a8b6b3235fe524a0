#include "semnav/sim/robot.h"

#include <algorithm>
#include <cmath>

#include "semnav/core/angle.h"

namespace semnav::sim {

Status EncoderErrorOptions::Validate() const {
  for (double bias : {left_diameter_bias, right_diameter_bias, axle_bias}) {
    if (!(std::abs(bias) < 0.2)) return MakeError(ErrorCode::kInvalidArgument, "encoder biases must be in (-0.2, 0.2)");
  }
  if (!(slip_sigma >= 0.0 && turn_slip_sigma >= 0.0)) {
    return MakeError(ErrorCode::kInvalidArgument, "slip sigmas must be >= 0");
  }
  return Status::Ok();
}

Status FollowerOptions::Validate() const {
  if (!(turn_in_place_speed > 0.0 && waypoint_tolerance > 0.0 && turn_in_place_angle > 0.0 && heading_gain > 0.0 && slow_down_distance > 0.0)) {
    return MakeError(ErrorCode::kInvalidArgument, "follower options must be > 0");
  }
  return Status::Ok();
}

RouteFollower::RouteFollower(const RobotSpec& robot, const FollowerOptions& options, std::vector<Eigen::Vector2d> route)
    : robot_(robot), options_(options), route_(std::move(route)) {}

namespace {
double Approach(double current, double target, double max_step) {
  return current + std::clamp(target - current, -max_step, max_step);
}
}  // namespace

Twist RouteFollower::Step(const Pose2& pose, const Twist& current, double dt) {
  Twist target;
  while (next_ < route_.size() && (route_[next_] - pose.translation()).norm() < options_.waypoint_tolerance) ++next_;
  if (next_ < route_.size()) {
    const Eigen::Vector2d to_goal = route_[next_] - pose.translation();
    const double distance = to_goal.norm();
    const double error = WrapAngle(std::atan2(to_goal.y(), to_goal.x()) - pose.theta());
    target.w = std::clamp(options_.heading_gain * error, -robot_.max_angular_speed, robot_.max_angular_speed);
    if (std::abs(error) >= options_.turn_in_place_angle) {
      target.w = std::clamp(target.w, -options_.turn_in_place_speed, options_.turn_in_place_speed);
    } else {
      // Drive, slower near the waypoint and while the heading is still off.
      const double ramp = std::min(1.0, distance / options_.slow_down_distance);
      target.v = robot_.max_linear_speed * std::max(0.15, ramp) * std::cos(error);
    }
  }
  Twist next;
  next.v = Approach(current.v, target.v, robot_.max_linear_accel * dt);
  next.w = Approach(current.w, target.w, robot_.max_angular_accel * dt);
  return next;
}

Pose2 IntegrateTwist(const Pose2& pose, const Twist& twist, double dt) {
  const double dtheta = twist.w * dt;
  if (std::abs(dtheta) < 1e-9) {
    return Pose2(pose.x() + twist.v * dt * std::cos(pose.theta()), pose.y() + twist.v * dt * std::sin(pose.theta()),
                 pose.theta());
  }
  const double r = twist.v / twist.w;
  return Pose2(pose.x() + r * (std::sin(pose.theta() + dtheta) - std::sin(pose.theta())),
               pose.y() - r * (std::cos(pose.theta() + dtheta) - std::cos(pose.theta())), pose.theta() + dtheta);
}

WheelEncoders::WheelEncoders(const RobotSpec& robot, const EncoderErrorOptions& options)
    : robot_(robot), options_(options) {}

void WheelEncoders::Advance(const Twist& twist, double dt, std::mt19937_64& rng) {
  const double axle = robot_.axle_length * (1.0 + options_.axle_bias);
  const double left_travel = (twist.v - 0.5 * axle * twist.w) * dt;   // ground distance of each wheel
  const double right_travel = (twist.v + 0.5 * axle * twist.w) * dt;
  std::normal_distribution<double> unit(0.0, 1.0);
  // Slip: the wheel turns more or less than the ground it covers; random-walk noise with variance
  // proportional to the distance travelled, plus extra slip while turning.
  auto slip = [&](double travel) {
    const double random_walk = options_.slip_sigma * std::sqrt(std::abs(travel)) * unit(rng);
    const double turning = options_.turn_slip_sigma * std::abs(0.5 * axle * twist.w * dt) * unit(rng);
    return travel + random_walk + turning;
  };
  const double counts_per_metre_left =
      robot_.gear_ratio * robot_.encoder_resolution / (kPi * robot_.wheel_diameter * (1.0 + options_.left_diameter_bias));
  const double counts_per_metre_right =
      robot_.gear_ratio * robot_.encoder_resolution / (kPi * robot_.wheel_diameter * (1.0 + options_.right_diameter_bias));
  left_counts_ += slip(left_travel) * counts_per_metre_left;
  right_counts_ += slip(right_travel) * counts_per_metre_right;
}

std::int64_t WheelEncoders::left() const { return static_cast<std::int64_t>(std::floor(left_counts_)); }
std::int64_t WheelEncoders::right() const { return static_cast<std::int64_t>(std::floor(right_counts_)); }

slam::WheelOdometryOptions NominalOdometry(const RobotSpec& robot) {
  slam::WheelOdometryOptions options;
  options.encoder_resolution = robot.encoder_resolution;
  options.gear_ratio = robot.gear_ratio;
  options.wheel_diameter = robot.wheel_diameter;
  options.wheel_base = robot.axle_length;
  return options;
}

}  // namespace semnav::sim
