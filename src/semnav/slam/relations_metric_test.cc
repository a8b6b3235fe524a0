#include "semnav/slam/relations_metric.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "semnav/core/testing/shared_data.h"

namespace semnav::slam {
namespace {

TEST(RelationsMetric, ReproducesAHandComputedThreeRelationExample) {
  // Trajectory: poses at t = 0, 1, 2 (the third rotated by 90 deg).
  const std::vector<TimedPose> trajectory = {{0.0, Pose2(0, 0, 0)}, {1.0, Pose2(1, 0, 0)}, {2.0, Pose2(1, 1, kPi / 2)}};
  // Estimated relations: d01 = (1, 0, 0); d12 = (0, 1, 90 deg); d02 = (1, 1, 90 deg).
  // Ground truth chosen so that:
  //   r1: (1.0, 0.0, 0)     -> e_t = 0.0, e_r = 0 deg
  //   r2: (0.0, 0.7, 80deg) -> e_t = 0.3, e_r = 10 deg
  //   r3: (1.4, 1.0, 90deg) -> e_t = 0.4, e_r = 0 deg
  const std::vector<Relation> relations = {{0.0, 1.0, Pose2(1.0, 0.0, 0.0)},
                                           {1.0, 2.0, Pose2(0.0, 0.7, DegToRad(80))},
                                           {0.0, 2.0, Pose2(1.4, 1.0, kPi / 2)}};
  auto report = EvaluateRelations(trajectory, relations, {});
  ASSERT_TRUE(report.ok()) << report.error().ToString();
  EXPECT_EQ(report->relations, 3);
  EXPECT_EQ(report->ends_bridged, 0);
  // e_t = {0, 0.3, 0.4}: mean 0.7/3, population std sqrt((0.25/3) - (0.7/3)^2).
  EXPECT_NEAR(report->translation.mean, 0.7 / 3.0, 1e-9);
  EXPECT_NEAR(report->translation.stddev, std::sqrt(0.25 / 3.0 - 0.49 / 9.0), 1e-9);
  // e_t^2 = {0, 0.09, 0.16}: mean 0.25 / 3.
  EXPECT_NEAR(report->translation_squared.mean, 0.25 / 3.0, 1e-9);
  // e_r = {0, 10, 0} deg: mean 10/3, e_r^2 mean 100/3.
  EXPECT_NEAR(report->rotation.mean, 10.0 / 3.0, 1e-7);
  EXPECT_NEAR(report->rotation_squared.mean, 100.0 / 3.0, 1e-5);
  EXPECT_NEAR(report->max_translation, 0.4, 1e-9);
}

TEST(RelationsMetric, BridgesAGapWithRawOdometry) {
  // The trajectory lacks t = 5; odometry says the robot moved 0.5 m forward between t = 1 and t = 5.
  const std::vector<TimedPose> trajectory = {{0.0, Pose2(0, 0, 0)}, {1.0, Pose2(0, 1, kPi / 2)}};
  const std::vector<TimedPose> odometry = {{0.0, Pose2(10, 0, 0)}, {1.0, Pose2(11, 0, 0)}, {5.0, Pose2(11.5, 0, 0)}};
  const std::vector<Relation> relations = {{0.0, 5.0, Pose2(0.0, 1.5, kPi / 2)}};
  auto report = EvaluateRelations(trajectory, relations, odometry);
  ASSERT_TRUE(report.ok()) << report.error().ToString();
  EXPECT_EQ(report->ends_bridged, 1);
  EXPECT_NEAR(report->translation.mean, 0.0, 1e-9);
  // Without odometry the gap is an error that says what is missing.
  auto failed = EvaluateRelations(trajectory, relations, {});
  ASSERT_FALSE(failed.ok());
  EXPECT_NE(failed.error().message.find("5.000000"), std::string::npos);
}

TEST(RelationsMetric, ReadsRelationsAndNamesTheBadLine) {
  testing::TemporaryDirectory dir;
  const auto path = dir.path() / "bad.relations";
  std::ofstream(path) << "# comment\n1.0 2.0 0.1 0.2 0 0 0 0.3\n1.0 2.0 x\n";
  auto bad = ReadRelations(path);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().line, 3);
  std::ofstream(path) << "1.0 2.0 0.1 0.2 0 0 0 0.3\n";
  auto good = ReadRelations(path);
  ASSERT_TRUE(good.ok());
  ASSERT_EQ(good->size(), 1u);
  EXPECT_NEAR((*good)[0].delta.theta(), 0.3, 1e-12);
}

TEST(RelationsMetric, ReadsTheSharedIntelRelations) {
  SEMNAV_REQUIRE_SHARED_DATA(shared);
  auto relations = ReadRelations(shared / "datasets/laser/intel/intel.relations");
  ASSERT_TRUE(relations.ok()) << relations.error().ToString();
  EXPECT_EQ(relations->size(), 2984u);  // README
}

}  // namespace
}  // namespace semnav::slam
