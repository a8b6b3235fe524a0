#include "semnav/perception/detection_eval.h"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "semnav/core/coco_classes.h"
#include "semnav/perception/nms.h"

namespace semnav::perception {

Result<std::vector<GroundTruthBox>> ReadYoloLabelFile(const std::filesystem::path& path, int w, int h,
                                                      std::span<const std::string> class_names) {
  std::ifstream in(path);
  if (!in) return MakeError(ErrorCode::kNotFound, "label file not found").WithFile(path.string());
  std::vector<GroundTruthBox> boxes;
  int number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::istringstream f(line);
    int id = -1;
    float cx = 0, cy = 0, bw = 0, bh = 0;
    if (!(f >> id >> cx >> cy >> bw >> bh)) {
      return MakeError(ErrorCode::kParseError, "expected 'class cx cy w h'").WithFile(path.string()).WithLine(number);
    }
    if (id < 0 || id >= static_cast<int>(class_names.size())) {
      return MakeError(ErrorCode::kParseError, fmt::format("class id {} is not in 0..{}", id, class_names.size() - 1))
          .WithFile(path.string()).WithLine(number);
    }
    const float pw = bw * static_cast<float>(w);
    const float ph = bh * static_cast<float>(h);
    boxes.push_back({CanonicalClassName(class_names[static_cast<size_t>(id)]),
                     {cx * static_cast<float>(w) - 0.5F * pw, cy * static_cast<float>(h) - 0.5F * ph, pw, ph}});
  }
  return boxes;
}

DetectionEvaluator::DetectionEvaluator(DetectionEvaluatorOptions options) : options_(std::move(options)) {}

void DetectionEvaluator::AddImage(const std::vector<msg::Detection2D>& detections,
                                  const std::vector<GroundTruthBox>& ground_truth) {
  ++images_;
  std::map<std::string, std::vector<const GroundTruthBox*>> truth_by_class;
  for (const GroundTruthBox& g : ground_truth) {
    if (!options_.model_classes.empty() && options_.model_classes.count(g.class_name) == 0) {
      ++skipped_;
      continue;
    }
    truth_by_class[g.class_name].push_back(&g);
    ++ground_truth_[g.class_name];
  }
  std::vector<const msg::Detection2D*> ranked;
  for (const auto& d : detections) ranked.push_back(&d);
  std::stable_sort(ranked.begin(), ranked.end(), [](auto* a, auto* b) { return a->score > b->score; });
  std::map<const GroundTruthBox*, bool> taken;
  for (const msg::Detection2D* d : ranked) {
    const cv::Rect2f box(static_cast<float>(d->bbox.min_x()), static_cast<float>(d->bbox.min_y()),
                         static_cast<float>(d->bbox.size_x), static_cast<float>(d->bbox.size_y));
    const GroundTruthBox* best = nullptr;
    float best_iou = 0.0F;
    for (const GroundTruthBox* g : truth_by_class[d->class_name]) {
      const float iou = IntersectionOverUnion(box, g->box);
      if (iou > best_iou) {
        best_iou = iou;
        best = g;
      }
    }
    // VOC rule: the best-overlapping box decides; if it is already taken this is a duplicate (FP).
    const bool tp = best != nullptr && best_iou >= options_.iou_threshold && !taken[best];
    if (tp) taken[best] = true;
    scored_[d->class_name].push_back({d->score, tp});
  }
}

double AveragePrecision(const std::vector<bool>& tp_by_rank, int ground_truth) {
  if (ground_truth <= 0) return 0.0;
  std::vector<double> recall = {0.0};
  std::vector<double> precision = {0.0};
  int tp = 0;
  for (size_t i = 0; i < tp_by_rank.size(); ++i) {
    tp += tp_by_rank[i] ? 1 : 0;
    recall.push_back(static_cast<double>(tp) / ground_truth);
    precision.push_back(static_cast<double>(tp) / static_cast<double>(i + 1));
  }
  recall.push_back(1.0);
  precision.push_back(0.0);
  for (size_t i = precision.size() - 1; i > 0; --i) precision[i - 1] = std::max(precision[i - 1], precision[i]);
  double ap = 0.0;
  for (size_t i = 1; i < recall.size(); ++i) ap += (recall[i] - recall[i - 1]) * precision[i];
  return ap;
}

DetectionEvaluation DetectionEvaluator::Finish() const {
  DetectionEvaluation out;
  out.images = images_;
  out.skipped_ground_truth = skipped_;
  std::set<std::string> names;
  for (const auto& [name, count] : ground_truth_) names.insert(name);
  for (const auto& [name, list] : scored_) names.insert(name);
  double ap_sum = 0.0;
  int ap_classes = 0;
  for (const std::string& name : names) {
    ClassEvaluation c;
    c.name = name;
    c.ground_truth = ground_truth_.count(name) ? ground_truth_.at(name) : 0;
    std::vector<Scored> list = scored_.count(name) ? scored_.at(name) : std::vector<Scored>{};
    std::stable_sort(list.begin(), list.end(), [](const Scored& a, const Scored& b) { return a.score > b.score; });
    std::vector<bool> ranks;
    for (const Scored& s : list) {
      ranks.push_back(s.true_positive);
      c.true_positives += s.true_positive ? 1 : 0;
    }
    c.detections = static_cast<int>(list.size());
    c.precision = c.detections > 0 ? static_cast<double>(c.true_positives) / c.detections : 0.0;
    c.recall = c.ground_truth > 0 ? static_cast<double>(c.true_positives) / c.ground_truth : 0.0;
    c.average_precision = AveragePrecision(ranks, c.ground_truth);
    if (c.ground_truth > 0) {
      ap_sum += c.average_precision;
      ++ap_classes;
    }
    out.classes.push_back(std::move(c));
  }
  out.mean_average_precision = ap_classes > 0 ? ap_sum / ap_classes : 0.0;
  return out;
}

}  // namespace semnav::perception
