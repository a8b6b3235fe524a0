#include "semnav/objects/evaluation.h"

#include <gtest/gtest.h>

namespace semnav::objects {
namespace {

MappedObject At(const std::string& name, double x, double y) { return {"", name, {x, y, 0.0}, {}, 0.0, 1.0, 1}; }

TEST(Evaluation, CountsAClusterAsOneTruePositiveAndTheRestFalsePositives) {
  // Seed 002 table 4 style: a bottle with a cluster of three plots, a can found once, a missed glass.
  const std::vector<MappedObject> truth = {At("bottle", 0, 0), At("can", 2, 0), At("glass", 4, 0)};
  const std::vector<MappedObject> mapped = {At("bottle", 0.05, 0), At("bottle", 0.2, 0.1), At("bottle", -0.3, 0),
                                            At("can", 2.1, 0), At("glass", 5.0, 0)};
  const Evaluation e = EvaluateObjectMap(mapped, truth, EvaluationOptions{});
  EXPECT_EQ(e.per_class.at("bottle").true_positives, 1);
  EXPECT_EQ(e.per_class.at("bottle").false_positives, 2);
  EXPECT_EQ(e.per_class.at("glass").false_negatives, 1);
  EXPECT_EQ(e.per_class.at("glass").false_positives, 1);
  EXPECT_EQ(e.overall.true_positives, 2);
  EXPECT_EQ(e.overall.false_positives, 3);
  EXPECT_EQ(e.overall.false_negatives, 1);
  EXPECT_DOUBLE_EQ(e.overall.precision(), 2.0 / 5.0);
  EXPECT_DOUBLE_EQ(e.overall.recall(), 2.0 / 3.0);
  EXPECT_NEAR(e.median_error, 0.075, 1e-12);
  EXPECT_EQ(e.match_of_mapped[0], 0);
  const std::string table = FormatEvaluationTable(e);
  EXPECT_NE(table.find("Precision"), std::string::npos);
  EXPECT_NE(table.find("40.0%"), std::string::npos);
}

TEST(Evaluation, OptimalMatchingFindsMoreTruePositivesThanGreedy) {
  // Greedy pairs mapped[0] with truth[1] (0.1 m) and strands truth[0]; optimal pairs both.
  const std::vector<MappedObject> truth = {At("chair", 0.0, 0), At("chair", 0.5, 0)};
  const std::vector<MappedObject> mapped = {At("chair", 0.4, 0), At("chair", 0.95, 0)};
  EvaluationOptions options;
  options.match_distance = 0.5;
  EXPECT_EQ(EvaluateObjectMap(mapped, truth, options).overall.true_positives, 2);
  options.optimal = false;
  EXPECT_EQ(EvaluateObjectMap(mapped, truth, options).overall.true_positives, 1);
}

TEST(Evaluation, ClassMustAgreeAndPercentileInterpolates) {
  const Evaluation e = EvaluateObjectMap({At("couch", 0, 0)}, {At("chair", 0, 0)}, EvaluationOptions{});
  EXPECT_EQ(e.overall.true_positives, 0);
  EXPECT_EQ(e.overall.false_positives, 1);
  EXPECT_EQ(e.overall.false_negatives, 1);
  EXPECT_DOUBLE_EQ(Percentile({1, 2, 3, 4, 5}, 50), 3.0);
  EXPECT_DOUBLE_EQ(Percentile({0, 10}, 95), 9.5);
  EXPECT_DOUBLE_EQ(Percentile({}, 95), 0.0);
}

}  // namespace
}  // namespace semnav::objects
