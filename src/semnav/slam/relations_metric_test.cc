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

TEST(RelationsConsistency, MeasuresHowFarTrianglesOfRelationsMissClosing) {
  // d01 d12 = (1, 0, 0) (0, 1, 90 deg) = (1, 1, 90 deg); the given d02 misses it by 0.1 m and 2 deg.
  // d13 d32 = (0.5, 0, 0) (-0.5, 1, 90 deg) = (0, 1, 90 deg) = d12: a second triangle that closes.
  // A repeat of 0 -> 1 with another delta counts once (its first line), an end 0.4 ms off is the same
  // scan, and 2 -> 4 closes nothing.
  const std::vector<Relation> relations = {{0.0, 1.0, Pose2(1.0, 0.0, 0.0)},
                                           {1.0, 2.0, Pose2(0.0, 1.0, kPi / 2)},
                                           {0.0004, 2.0, Pose2(1.1, 1.0, kPi / 2 + DegToRad(2.0))},
                                           {0.0, 1.0, Pose2(5.0, 0.0, 0.0)},
                                           {1.0, 3.0, Pose2(0.5, 0.0, 0.0)},
                                           {3.0, 2.0, Pose2(-0.5, 1.0, kPi / 2)},
                                           {2.0, 4.0, Pose2(1.0, 0.0, 0.0)}};
  const RelationsConsistency c = CheckRelationsConsistency(relations);
  EXPECT_EQ(c.triangles, 2);
  EXPECT_NEAR(c.translation.mean, 0.05, 1e-9);
  EXPECT_NEAR(c.rotation.mean, 1.0, 1e-9);
  EXPECT_NEAR(c.per_relation_translation(), 0.05 / std::sqrt(3.0), 1e-12);
  // With a tolerance below the 0.4 ms offset the first triangle is open.
  EXPECT_EQ(CheckRelationsConsistency(relations, 1e-4).triangles, 1);
}

TEST(RelationsConsistency, TheAcesRelationsMissClosingByCentimetres) {
  // 28 triangles, each two relations that close the loop back to the start and one short one; an
  // independent script over the same file gave a mean residual of 0.0568 m.
  SEMNAV_REQUIRE_SHARED_DATA(shared);
  const auto relations = ReadRelations(shared / "datasets/laser/aces/aces.relations").ValueOrThrow();
  const RelationsConsistency c = CheckRelationsConsistency(relations);
  EXPECT_EQ(c.triangles, 28);
  EXPECT_NEAR(c.translation.mean, 0.0568, 0.0005);
}

}  // namespace
}  // namespace semnav::slam
