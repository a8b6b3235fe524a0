#include "semnav/perception/detection_eval.h"

#include <gtest/gtest.h>

#include "semnav/core/atomic_file.h"
#include "semnav/core/testing/shared_data.h"

namespace semnav::perception {
namespace {

msg::Detection2D Det(const std::string& name, double score, double x, double y, double w, double h) {
  msg::Detection2D d;
  d.class_name = name;
  d.score = score;
  d.bbox = msg::BoundingBox2D::FromXywh(x, y, w, h);
  return d;
}

TEST(DetectionEvalTest, AveragePrecisionIsTheInterpolatedArea) {
  // Ranks TP, FP, TP with 2 ground truth: (recall, precision) = (0.5, 1), (0.5, 0.5), (1, 2/3).
  // Interpolated: 0.5 * 1 + 0.5 * 2/3 = 5/6.
  EXPECT_NEAR(AveragePrecision({true, false, true}, 2), 5.0 / 6.0, 1e-12);
  EXPECT_DOUBLE_EQ(AveragePrecision({true, true}, 2), 1.0);
  EXPECT_DOUBLE_EQ(AveragePrecision({false, false}, 2), 0.0);
  EXPECT_DOUBLE_EQ(AveragePrecision({true}, 4), 0.25);
  EXPECT_DOUBLE_EQ(AveragePrecision({}, 0), 0.0);
}

TEST(DetectionEvalTest, MatchesPerClassAtIouHalfAndCountsDuplicatesAsFalse) {
  DetectionEvaluator evaluator({});
  const std::vector<GroundTruthBox> truth = {{"tv", {0, 0, 10, 10}}, {"chair", {100, 100, 20, 20}}};
  evaluator.AddImage({Det("tv", 0.9, 1, 0, 10, 10),        // IoU 0.82: TP
                      Det("tv", 0.8, 0, 0, 10, 10),        // same box again: FP
                      Det("chair", 0.7, 110, 100, 20, 20),  // IoU 1/3: FP
                      Det("tv", 0.6, 100, 100, 20, 20)},   // right place, wrong class: FP
                     truth);
  const DetectionEvaluation e = evaluator.Finish();
  ASSERT_EQ(e.classes.size(), 2U);
  const ClassEvaluation& chair = e.classes[0];
  const ClassEvaluation& tv = e.classes[1];
  EXPECT_EQ(chair.name, "chair");
  EXPECT_EQ(chair.true_positives, 0);
  EXPECT_DOUBLE_EQ(chair.recall, 0.0);
  EXPECT_EQ(tv.detections, 3);
  EXPECT_EQ(tv.true_positives, 1);
  EXPECT_NEAR(tv.precision, 1.0 / 3.0, 1e-12);
  EXPECT_DOUBLE_EQ(tv.recall, 1.0);
  EXPECT_DOUBLE_EQ(tv.average_precision, 1.0);
  EXPECT_DOUBLE_EQ(e.mean_average_precision, 0.5);
}

TEST(DetectionEvalTest, ClassesTheModelLacksAreSkipped) {
  DetectionEvaluatorOptions o;
  o.model_classes = {"person"};
  DetectionEvaluator evaluator(o);
  evaluator.AddImage({Det("person", 0.9, 0, 0, 10, 10)}, {{"person", {0, 0, 10, 10}}, {"cup", {5, 5, 2, 2}}});
  const DetectionEvaluation e = evaluator.Finish();
  EXPECT_EQ(e.skipped_ground_truth, 1);
  EXPECT_DOUBLE_EQ(e.mean_average_precision, 1.0);
}

TEST(DetectionEvalTest, LabelFilesAreReadAndBadLinesNamed) {
  semnav::testing::TemporaryDirectory dir;
  const std::vector<std::string> names = {"person", "sofa"};
  ASSERT_TRUE(WriteFileAtomically(dir.path() / "a.txt", "1 0.5 0.5 0.2 0.4\n\n0 0.1 0.1 0.2 0.2\n").ok());
  auto boxes = ReadYoloLabelFile(dir.path() / "a.txt", 100, 50, names);
  ASSERT_TRUE(boxes.ok()) << boxes.error().ToString();
  ASSERT_EQ(boxes->size(), 2U);
  EXPECT_EQ((*boxes)[0].class_name, "couch");
  EXPECT_FLOAT_EQ((*boxes)[0].box.x, 40.0F);
  EXPECT_FLOAT_EQ((*boxes)[0].box.height, 20.0F);
  ASSERT_TRUE(WriteFileAtomically(dir.path() / "b.txt", "0 0.5 0.5 0.2 0.4\n7 0.5 0.5 0.1 0.1\n").ok());
  auto bad = ReadYoloLabelFile(dir.path() / "b.txt", 100, 50, names);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().line, 2);
}

}  // namespace
}  // namespace semnav::perception
