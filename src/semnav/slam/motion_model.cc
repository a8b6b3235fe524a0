#include "semnav/slam/motion_model.h"

#include <cmath>
#include <string>

namespace semnav::slam {
namespace {

double NormalPdf(double x, double stddev) {
  return std::exp(-0.5 * x * x / (stddev * stddev)) / (std::sqrt(2.0 * kPi) * stddev);
}

}  // namespace

Status OdometryMotionModelOptions::Validate() const {
  const std::pair<double, const char*> fields[] = {{alpha1, "alpha1"},
                                                   {alpha2, "alpha2"},
                                                   {alpha3, "alpha3"},
                                                   {alpha4, "alpha4"},
                                                   {min_translation_stddev, "min_translation_stddev"},
                                                   {min_rotation_stddev, "min_rotation_stddev"}};
  for (const auto& [value, name] : fields) {
    if (!std::isfinite(value) || value < 0.0) {
      return MakeError(ErrorCode::kInvalidArgument, "must be >= 0, got " + std::to_string(value)).WithField(name);
    }
  }
  if (min_translation_stddev <= 0.0 || min_rotation_stddev <= 0.0) {
    return MakeError(ErrorCode::kInvalidArgument, "the minimum standard deviations must be > 0")
        .WithField("min_translation_stddev");
  }
  return Status::Ok();
}

RotTransRot DecomposeOdometry(const Pose2& odom_prev, const Pose2& odom_curr) {
  const double dx = odom_curr.x() - odom_prev.x();
  const double dy = odom_curr.y() - odom_prev.y();
  RotTransRot u;
  u.trans = std::hypot(dx, dy);
  // Below a tenth of a millimetre the direction of travel is noise: treat it as a pure rotation.
  u.rot1 = u.trans < 1e-4 ? 0.0 : WrapAngle(std::atan2(dy, dx) - odom_prev.theta());
  if (std::abs(u.rot1) > kPi / 2.0) {  // driving backwards
    u.rot1 = WrapAngle(u.rot1 + kPi);
    u.trans = -u.trans;
  }
  u.rot2 = WrapAngle(odom_curr.theta() - odom_prev.theta() - u.rot1);
  return u;
}

OdometryMotionModel::OdometryMotionModel(const OdometryMotionModelOptions& options) : options_(options) {
  options_.Validate().ThrowIfError();
}

RotTransRot OdometryMotionModel::StdDevs(const RotTransRot& u) const {
  const double r1 = u.rot1 * u.rot1;
  const double t2 = u.trans * u.trans;
  const double r2 = u.rot2 * u.rot2;
  RotTransRot s;
  s.rot1 = std::max(options_.min_rotation_stddev, std::sqrt(options_.alpha1 * r1 + options_.alpha2 * t2));
  s.trans = std::max(options_.min_translation_stddev, std::sqrt(options_.alpha3 * t2 + options_.alpha4 * (r1 + r2)));
  s.rot2 = std::max(options_.min_rotation_stddev, std::sqrt(options_.alpha1 * r2 + options_.alpha2 * t2));
  return s;
}

Pose2 OdometryMotionModel::Sample(const Pose2& pose_prev, const Pose2& odom_prev, const Pose2& odom_curr,
                                  std::mt19937_64& rng) const {
  const RotTransRot u = DecomposeOdometry(odom_prev, odom_curr);
  const RotTransRot s = StdDevs(u);
  std::normal_distribution<double> normal(0.0, 1.0);
  const double rot1 = u.rot1 - s.rot1 * normal(rng);
  const double trans = u.trans - s.trans * normal(rng);
  const double rot2 = u.rot2 - s.rot2 * normal(rng);
  const double heading = pose_prev.theta() + rot1;
  return Pose2(pose_prev.x() + trans * std::cos(heading), pose_prev.y() + trans * std::sin(heading),
               heading + rot2);
}

Pose2 OdometryMotionModel::Sample(const Pose2& pose_prev, const OdometryIncrement& ticks_increment,
                                  std::mt19937_64& rng) const {
  return Sample(pose_prev, Pose2::Identity(), ApplyIncrement(Pose2::Identity(), ticks_increment), rng);
}

double OdometryMotionModel::Likelihood(const Pose2& pose_curr, const Pose2& pose_prev, const Pose2& odom_prev,
                                       const Pose2& odom_curr) const {
  const RotTransRot u = DecomposeOdometry(odom_prev, odom_curr);
  const RotTransRot x = DecomposeOdometry(pose_prev, pose_curr);
  const RotTransRot s = StdDevs(u);
  return NormalPdf(WrapAngle(u.rot1 - x.rot1), s.rot1) * NormalPdf(u.trans - x.trans, s.trans) *
         NormalPdf(WrapAngle(u.rot2 - x.rot2), s.rot2);
}

double OdometryMotionModel::Likelihood(const Pose2& pose_curr, const Pose2& pose_prev,
                                       const OdometryIncrement& ticks_increment) const {
  return Likelihood(pose_curr, pose_prev, Pose2::Identity(), ApplyIncrement(Pose2::Identity(), ticks_increment));
}

}  // namespace semnav::slam
