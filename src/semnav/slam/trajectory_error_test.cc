#include "semnav/slam/trajectory_error.h"

#include <gtest/gtest.h>

#include <cmath>

namespace semnav::slam {
namespace {

// Ground truth: 36 poses on a circle of radius 2 m about the origin, 1 s apart, heading along it.
std::vector<TimedPose> Circle() {
  std::vector<TimedPose> truth;
  for (int i = 0; i < 36; ++i) {
    const double a = DegToRad(10.0 * i);
    truth.push_back({static_cast<double>(i), Pose2(2.0 * std::cos(a), 2.0 * std::sin(a), a + kPi / 2)});
  }
  return truth;
}

TEST(TrajectoryError, AGlobalRotationIsTheRawErrorAndTheFitRemovesIt) {
  // The estimate is the truth rotated by 10 deg about the origin, stamped 0.4 ms late, plus one pose
  // at t = 100 s that has no ground truth. Every position is off by the chord 2 R sin(5 deg), every
  // heading by 10 deg; the best rigid fit is the rotation back, after which nothing is left.
  const std::vector<TimedPose> truth = Circle();
  std::vector<TimedPose> estimate;
  const Pose2 rotation(0.0, 0.0, DegToRad(10.0));
  for (const TimedPose& p : truth) estimate.push_back({p.t + 4e-4, rotation * p.pose});
  estimate.push_back({100.0, Pose2()});
  const auto report = EvaluateTrajectory(estimate, truth);
  ASSERT_TRUE(report.ok()) << report.error().ToString();
  EXPECT_EQ(report->matched, 36);
  EXPECT_EQ(report->unmatched, 1);
  const double chord = 2.0 * 2.0 * std::sin(DegToRad(5.0));
  EXPECT_NEAR(report->translation.mean, chord, 1e-9);
  EXPECT_NEAR(report->translation.stddev, 0.0, 1e-9);
  EXPECT_NEAR(report->translation_rmse, chord, 1e-9);
  EXPECT_NEAR(report->rotation.mean, 10.0, 1e-9);
  EXPECT_NEAR(report->aligned_translation.mean, 0.0, 1e-9);
  EXPECT_NEAR(report->aligned_rotation.mean, 0.0, 1e-9);
  EXPECT_NEAR(report->T_truth_estimate.theta(), DegToRad(-10.0), 1e-9);
  EXPECT_NEAR(report->T_truth_estimate.translation().norm(), 0.0, 1e-9);
}

TEST(TrajectoryError, AShapeErrorSurvivesTheFit) {
  // Every other estimated position is pushed 0.1 m outwards, the rest 0.1 m inwards: the fit (by
  // symmetry the identity) cannot remove it, so raw and aligned errors are both 0.1 m.
  const std::vector<TimedPose> truth = Circle();
  std::vector<TimedPose> estimate;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    const Eigen::Vector2d p = truth[i].pose.translation();
    const double r = i % 2 == 0 ? 2.1 : 1.9;
    estimate.push_back({truth[i].t, Pose2(r / 2.0 * p.x(), r / 2.0 * p.y(), truth[i].pose.theta())});
  }
  const auto report = EvaluateTrajectory(estimate, truth);
  ASSERT_TRUE(report.ok()) << report.error().ToString();
  EXPECT_NEAR(report->translation.mean, 0.1, 1e-9);
  EXPECT_NEAR(report->aligned_translation.mean, 0.1, 1e-6);
  EXPECT_NEAR(report->T_truth_estimate.theta(), 0.0, 1e-9);
}

TEST(TrajectoryError, NoTimeOverlapIsAnError) {
  const std::vector<TimedPose> truth = Circle();
  const std::vector<TimedPose> estimate = {{50.0, Pose2()}, {51.0, Pose2()}, {0.01, Pose2()}};
  const auto report = EvaluateTrajectory(estimate, truth);
  ASSERT_FALSE(report.ok());
  EXPECT_EQ(report.error().code, ErrorCode::kInvalidArgument);
  EXPECT_NE(report.error().message.find("only 0 estimated poses"), std::string::npos) << report.error().message;
}

}  // namespace
}  // namespace semnav::slam
