#include "semnav/slam/trajectory_error.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace semnav::slam {
namespace {

double Rms(const std::vector<double>& values) {
  double sum = 0.0;
  for (double v : values) sum += v * v;
  return values.empty() ? 0.0 : std::sqrt(sum / static_cast<double>(values.size()));
}

// Translation and rotation errors of the pairs with the estimate mapped by T.
void Score(const std::vector<std::pair<Pose2, Pose2>>& pairs, const Pose2& T, MeanStd* translation, double* rmse,
           MeanStd* rotation) {
  std::vector<double> t, r;
  for (const auto& [estimate, truth] : pairs) {
    const Pose2 mapped = T * estimate;
    t.push_back((mapped.translation() - truth.translation()).norm());
    r.push_back(std::abs(RadToDeg(WrapAngle(mapped.theta() - truth.theta()))));
  }
  *translation = MeanStd::Of(t);
  *rmse = Rms(t);
  *rotation = MeanStd::Of(r);
}

}  // namespace

Status TrajectoryErrorOptions::Validate() const {
  if (!(max_time_difference >= 0.0) || !std::isfinite(max_time_difference)) {
    return MakeError(ErrorCode::kInvalidArgument, "must be >= 0").WithField("max_time_difference");
  }
  return Status::Ok();
}

Result<TrajectoryErrorReport> EvaluateTrajectory(const std::vector<TimedPose>& estimate,
                                                 const std::vector<TimedPose>& truth,
                                                 const TrajectoryErrorOptions& options) {
  if (Status s = options.Validate(); !s.ok()) return s.error();
  std::vector<TimedPose> sorted = truth;
  std::sort(sorted.begin(), sorted.end(), [](const TimedPose& a, const TimedPose& b) { return a.t < b.t; });
  TrajectoryErrorReport report;
  std::vector<std::pair<Pose2, Pose2>> pairs;
  for (const TimedPose& e : estimate) {
    const auto it =
        std::lower_bound(sorted.begin(), sorted.end(), e.t, [](const TimedPose& p, double t) { return p.t < t; });
    const TimedPose* nearest = nullptr;
    if (it != sorted.end()) nearest = &*it;
    if (it != sorted.begin() && (nearest == nullptr || e.t - std::prev(it)->t < nearest->t - e.t)) {
      nearest = &*std::prev(it);
    }
    if (nearest == nullptr || std::abs(nearest->t - e.t) > options.max_time_difference) {
      ++report.unmatched;
      continue;
    }
    pairs.emplace_back(e.pose, nearest->pose);
  }
  report.matched = static_cast<int>(pairs.size());
  if (pairs.size() < 2) {
    return MakeError(ErrorCode::kInvalidArgument, "only " + std::to_string(pairs.size()) +
                                                      " estimated poses have a ground-truth pose within " +
                                                      std::to_string(options.max_time_difference) + " s (need 2)");
  }
  Score(pairs, Pose2(), &report.translation, &report.translation_rmse, &report.rotation);
  // Dynamic-size matrices: with Matrix2Xd GCC 12 reports a false stringop-overread inside umeyama.
  Eigen::MatrixXd src(2, pairs.size()), dst(2, pairs.size());
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    src.col(static_cast<Eigen::Index>(i)) = pairs[i].first.translation();
    dst.col(static_cast<Eigen::Index>(i)) = pairs[i].second.translation();
  }
  // Least-squares rigid transform (Umeyama 1991, eq. 40-42), no scale.
  const Eigen::MatrixXd fit = Eigen::umeyama(src, dst, false);
  report.T_truth_estimate = Pose2(fit(0, 2), fit(1, 2), std::atan2(fit(1, 0), fit(0, 0)));
  Score(pairs, report.T_truth_estimate, &report.aligned_translation, &report.aligned_translation_rmse,
        &report.aligned_rotation);
  return report;
}

}  // namespace semnav::slam
