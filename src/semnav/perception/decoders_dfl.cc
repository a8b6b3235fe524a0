// Decoders of distribution (GFL) box heads: NanoDet-m and YOLOv8. Each box side is the expectation
// of a softmax over `bins` logits (Li et al. 2020, "Generalized Focal Loss", eq. 5), times the stride.

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "semnav/perception/decoders.h"
#include "semnav/perception/internal/tensor_utils.h"

namespace semnav::perception {

using internal::ArgMax;
using internal::DistributionExpectation;

namespace {

cv::Rect2f ClipToInput(float x1, float y1, float x2, float y2, const DecodeParams& p) {
  const auto W = static_cast<float>(p.input_width);
  const auto H = static_cast<float>(p.input_height);
  return internal::FromCorners(std::clamp(x1, 0.0F, W), std::clamp(y1, 0.0F, H), std::clamp(x2, 0.0F, W),
                               std::clamp(y2, 0.0F, H));
}

struct NanoDetLevel {
  cv::Mat cls;
  cv::Mat box;
};

}  // namespace

Result<std::vector<Candidate>> DecodeNanoDet(const Tensors& outputs, const DecodeParams& p) {
  const int bins = p.dfl_bins;
  const std::string expected = fmt::format("per stride a class map [N, C] and a box map [N, {}] (strides {})", 4 * bins,
                                           fmt::join(p.strides, ", "));
  if (outputs.size() != 2 * p.strides.size()) return internal::ShapeError("nanodet", expected, outputs);
  // Match outputs by shape: 4 * bins columns = box map, else class map; rows give the stride.
  std::map<int, NanoDetLevel> by_rows;
  for (const cv::Mat& t : outputs) {
    cv::Mat rows;
    if (!internal::AsRows(t, &rows)) return internal::ShapeError("nanodet", expected, outputs);
    NanoDetLevel& level = by_rows[rows.rows];
    if (rows.cols == 4 * bins && level.box.empty()) {
      level.box = rows;
    } else if (level.cls.empty()) {
      if (rows.cols != p.num_classes) return internal::ClassCountError(rows.cols, p.num_classes);
      level.cls = rows;
    } else {
      return internal::ShapeError("nanodet", expected, outputs);
    }
  }
  std::vector<Candidate> out;
  for (int s : p.strides) {
    const int gw = internal::GridCells(p.input_width, s);
    const auto it = by_rows.find(gw * internal::GridCells(p.input_height, s));
    if (it == by_rows.end() || it->second.cls.empty() || it->second.box.empty()) {
      return internal::ShapeError("nanodet", expected, outputs);
    }
    const auto fs = static_cast<float>(s);
    for (int k = 0; k < it->second.cls.rows; ++k) {
      float score = 0.0F;
      const int c = ArgMax(it->second.cls.ptr<float>(k), p.num_classes, &score);
      if (score < p.score_threshold) continue;
      const float cx = static_cast<float>(k % gw) * fs + (fs - 1.0F) / 2.0F;
      const float cy = static_cast<float>(k / gw) * fs + (fs - 1.0F) / 2.0F;
      const float* d = it->second.box.ptr<float>(k);
      const float left = DistributionExpectation(d, bins) * fs;
      const float top = DistributionExpectation(d + bins, bins) * fs;
      const float right = DistributionExpectation(d + 2 * bins, bins) * fs;
      const float bottom = DistributionExpectation(d + 3 * bins, bins) * fs;
      out.push_back({ClipToInput(cx - left, cy - top, cx + right, cy + bottom, p), c, score});
    }
  }
  return out;
}

namespace {

// [1, 4 + C, N] (channels first, as ultralytics exports it) or [1, N, 4 + C].
Result<std::vector<Candidate>> DecodeYoloV8Decoded(const cv::Mat& t, const DecodeParams& p) {
  const int a = t.size[1];
  const int b = t.size[2];
  // ultralytics exports channels first ([1, 84, 8400]); N is always far larger than 4 + C.
  const bool channels_first = (b == 4 + p.num_classes) ? false : (a == 4 + p.num_classes || a < b);
  const int n = channels_first ? b : a;
  const int ch = channels_first ? a : b;
  if (ch != 4 + p.num_classes) return internal::ClassCountError(ch - 4, p.num_classes);
  const auto* data = t.ptr<float>();
  auto at = [&](int i, int c) { return channels_first ? data[c * n + i] : data[i * ch + c]; };
  std::vector<Candidate> out;
  for (int i = 0; i < n; ++i) {
    int best_class = 0;
    float best = at(i, 4);
    for (int c = 1; c < p.num_classes; ++c) {
      const float v = at(i, 4 + c);
      if (v > best) {
        best = v;
        best_class = c;
      }
    }
    if (best < p.score_threshold) continue;
    out.push_back({internal::FromCentre(at(i, 0), at(i, 1), at(i, 2), at(i, 3)), best_class, best});
  }
  return out;
}

struct V8Level {
  const cv::Mat* box = nullptr;  // [1, 4 * bins (+ C), h, w]
  const cv::Mat* cls = nullptr;  // [1, C, h, w]; may be the same tensor as box
  int cls_offset = 0;            // first class channel in *cls
};

void DecodeV8Level(const V8Level& level, const DecodeParams& p, std::vector<Candidate>* out) {
  const int bins = p.dfl_bins;
  const int gh = level.box->size[2];
  const int gw = level.box->size[3];
  const int plane = gh * gw;
  const float stride = static_cast<float>(p.input_height) / static_cast<float>(gh);
  const auto* box = level.box->ptr<float>();
  const float* cls = level.cls->ptr<float>() + static_cast<size_t>(level.cls_offset) * plane;
  // Sigmoid is monotone: compare logits with logit(threshold) and take one sigmoid per kept cell.
  const float t = std::clamp(p.score_threshold, 1e-6F, 1.0F - 1e-6F);
  const float logit_threshold = std::log(t / (1.0F - t));
  std::vector<float> side(static_cast<size_t>(bins));
  for (int k = 0; k < plane; ++k) {
    int best_class = 0;
    float best = cls[k];
    for (int c = 1; c < p.num_classes; ++c) {
      if (cls[c * plane + k] > best) {
        best = cls[c * plane + k];
        best_class = c;
      }
    }
    if (best < logit_threshold) continue;
    float d[4];
    for (int s = 0; s < 4; ++s) {
      for (int i = 0; i < bins; ++i) side[static_cast<size_t>(i)] = box[(s * bins + i) * plane + k];
      d[s] = DistributionExpectation(side.data(), bins) * stride;
    }
    const float cx = (static_cast<float>(k % gw) + 0.5F) * stride;
    const float cy = (static_cast<float>(k / gw) + 0.5F) * stride;
    out->push_back({internal::FromCorners(cx - d[0], cy - d[1], cx + d[2], cy + d[3]), best_class,
                    internal::Sigmoid(best)});
  }
}

}  // namespace

Result<std::vector<Candidate>> DecodeYoloV8(const Tensors& outputs, const DecodeParams& p) {
  const int bins = p.dfl_bins;
  if (outputs.size() == 1 && outputs[0].dims == 3 && outputs[0].depth() == CV_32F && outputs[0].isContinuous()) {
    return DecodeYoloV8Decoded(outputs[0], p);
  }
  const std::string expected = fmt::format(
      "the raw head of a graph cut before decoding: per level [1, {} + C, H/s, W/s] (or [1, {}, h, w] and [1, C, h, "
      "w])",
      4 * bins, 4 * bins);
  std::map<int, V8Level> levels;  // by grid height
  for (const cv::Mat& t : outputs) {
    if (t.dims != 4 || t.size[0] != 1 || t.depth() != CV_32F || !t.isContinuous()) {
      return internal::ShapeError("yolov8", expected, outputs);
    }
    V8Level& level = levels[t.size[2]];
    const int ch = t.size[1];
    if (ch > 4 * bins) {
      if (ch - 4 * bins != p.num_classes) return internal::ClassCountError(ch - 4 * bins, p.num_classes);
      level = {&t, &t, 4 * bins};
    } else if (ch == 4 * bins && level.box == nullptr) {
      level.box = &t;
    } else {
      if (ch != p.num_classes) return internal::ClassCountError(ch, p.num_classes);
      level.cls = &t;
    }
  }
  std::vector<Candidate> out;
  for (const auto& [gh, level] : levels) {
    if (level.box == nullptr || level.cls == nullptr || level.box->size[3] != level.cls->size[3] ||
        level.cls->size[2] != gh) {
      return internal::ShapeError("yolov8", expected, outputs);
    }
    DecodeV8Level(level, p, &out);
  }
  return out;
}

}  // namespace semnav::perception
