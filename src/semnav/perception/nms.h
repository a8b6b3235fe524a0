#pragma once

// Non-maximum suppression over decoded candidates. OpenCV 4.6 has no cv::dnn::NMSBoxesBatched, so
// class-aware NMS groups the candidates by class and runs cv::dnn::NMSBoxes once per class.

#include <vector>

#include "semnav/perception/decoders.h"

namespace semnav::perception {

struct NmsOptions {
  float iou_threshold = 0.45F;  // a box is dropped when IoU with a better kept box is > this
  bool class_agnostic = false;  // true: boxes of different classes suppress each other too
};

// Indices into `candidates` of the boxes kept, best score first (ties: lower index first).
std::vector<int> NonMaximumSuppression(const std::vector<Candidate>& candidates, const NmsOptions& options);

// Intersection over union of two boxes (0 when either is empty).
float IntersectionOverUnion(const cv::Rect2f& a, const cv::Rect2f& b);

}  // namespace semnav::perception
