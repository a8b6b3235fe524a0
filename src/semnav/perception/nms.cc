#include "semnav/perception/nms.h"

#include <algorithm>
#include <map>
#include <opencv2/dnn.hpp>

namespace semnav::perception {

std::vector<int> NonMaximumSuppression(const std::vector<Candidate>& candidates, const NmsOptions& options) {
  std::map<int, std::vector<int>> groups;  // class (or one group) -> candidate indices
  for (int i = 0; i < static_cast<int>(candidates.size()); ++i) {
    groups[options.class_agnostic ? 0 : candidates[static_cast<size_t>(i)].class_index].push_back(i);
  }
  std::vector<int> kept;
  std::vector<cv::Rect2d> boxes;
  std::vector<float> scores;
  std::vector<int> keep;
  for (const auto& [group, members] : groups) {
    boxes.clear();
    scores.clear();
    for (int i : members) {
      const Candidate& c = candidates[static_cast<size_t>(i)];
      boxes.emplace_back(c.box.x, c.box.y, c.box.width, c.box.height);
      scores.push_back(c.score);
    }
    // Score threshold 0 (OpenCV asserts >= 0 and keeps scores > it): the decoders already applied
    // the card's threshold.
    cv::dnn::NMSBoxes(boxes, scores, 0.0F, options.iou_threshold, keep);
    for (int k : keep) kept.push_back(members[static_cast<size_t>(k)]);
  }
  std::stable_sort(kept.begin(), kept.end(), [&](int a, int b) {
    const float sa = candidates[static_cast<size_t>(a)].score;
    const float sb = candidates[static_cast<size_t>(b)].score;
    return sa != sb ? sa > sb : a < b;
  });
  return kept;
}

float IntersectionOverUnion(const cv::Rect2f& a, const cv::Rect2f& b) {
  const float inter = (a & b).area();
  const float uni = a.area() + b.area() - inter;
  return uni > 0.0F ? inter / uni : 0.0F;
}

}  // namespace semnav::perception
