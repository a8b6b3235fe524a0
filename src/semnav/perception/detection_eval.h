#pragma once

// Detection accuracy against ground-truth boxes: per-class precision and recall at one IoU
// threshold (0.5) and average precision, PASCAL VOC 2010+ style (all-point interpolated area under
// the precision/recall curve; Everingham et al. 2010, sec. 4.2), and their mean (mAP@0.5).
// Matching: within a class, detections best score first; each takes the unmatched ground-truth box
// it overlaps most, a true positive when IoU >= the threshold; a box matched twice counts once.

#include <filesystem>
#include <map>
#include <set>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <opencv2/core.hpp>

#include "semnav/core/error.h"
#include "semnav/messages/image.h"

namespace semnav::perception {

struct GroundTruthBox {
  std::string class_name;  // official COCO spelling
  cv::Rect2f box;          // pixels
};

// A YOLO label file (`class cx cy w h`, normalised) as pixel boxes of a w x h image; ids name
// `class_names`. Errors name file and line.
Result<std::vector<GroundTruthBox>> ReadYoloLabelFile(const std::filesystem::path& path, int image_width,
                                                      int image_height, std::span<const std::string> class_names);

struct ClassEvaluation {
  std::string name;
  int ground_truth = 0;
  int detections = 0;
  int true_positives = 0;
  double precision = 0.0;  // TP / detections (0 without detections)
  double recall = 0.0;     // TP / ground truth
  double average_precision = 0.0;
};

struct DetectionEvaluation {
  std::vector<ClassEvaluation> classes;  // every class with ground truth or detections, by name
  double mean_average_precision = 0.0;   // over classes with ground truth
  int images = 0;
  int skipped_ground_truth = 0;          // boxes of classes the model cannot output
};

struct DetectionEvaluatorOptions {
  float iou_threshold = 0.5F;
  // Classes the model can output (official names); ground truth of other classes is skipped, so a
  // VOC-20 or person-only model is judged on its own classes. Empty: evaluate every class.
  std::set<std::string> model_classes;
};

class DetectionEvaluator {
 public:
  explicit DetectionEvaluator(DetectionEvaluatorOptions options);
  void AddImage(const std::vector<msg::Detection2D>& detections, const std::vector<GroundTruthBox>& ground_truth);
  DetectionEvaluation Finish() const;

 private:
  struct Scored {
    double score;
    bool true_positive;
  };
  DetectionEvaluatorOptions options_;
  std::map<std::string, std::vector<Scored>> scored_;
  std::map<std::string, int> ground_truth_;
  int images_ = 0;
  int skipped_ = 0;
};

// All-point interpolated AP of detections sorted by descending score (VOC 2010+).
double AveragePrecision(const std::vector<bool>& true_positive_by_rank, int ground_truth);

}  // namespace semnav::perception
