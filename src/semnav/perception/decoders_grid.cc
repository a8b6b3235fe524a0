// Decoders of one-tensor grid heads: FastestDet (NCHW map) and Yolo-FastestV2 (cells x columns).

#include <fmt/format.h>

#include <cmath>

#include "semnav/perception/decoders.h"
#include "semnav/perception/internal/tensor_utils.h"

namespace semnav::perception {

using internal::ArgMax;
using internal::Sigmoid;

Result<std::vector<Candidate>> DecodeFastestDet(const Tensors& outputs, const DecodeParams& p) {
  if (outputs.size() != 1 || outputs[0].dims != 4 || outputs[0].size[0] != 1 || outputs[0].size[1] < 6 ||
      outputs[0].depth() != CV_32F || !outputs[0].isContinuous()) {
    return internal::ShapeError("fastestdet", "one [1, 5 + C, H/16, W/16]", outputs);
  }
  const cv::Mat& t = outputs[0];
  const int channels = t.size[1];
  const int gh = t.size[2];
  const int gw = t.size[3];
  if (channels - 5 != p.num_classes) return internal::ClassCountError(channels - 5, p.num_classes);
  const int plane = gh * gw;
  const auto* data = t.ptr<float>();
  const auto W = static_cast<float>(p.input_width);
  const auto H = static_cast<float>(p.input_height);
  std::vector<Candidate> out;
  for (int gy = 0; gy < gh; ++gy) {
    for (int gx = 0; gx < gw; ++gx) {
      const int k = gy * gw + gx;
      const float obj = data[k];
      // score = obj^0.6 * cls^0.4 <= obj^0.6 (cls <= 1): skip hopeless cells before the class loop.
      if (std::pow(obj, 0.6F) < p.score_threshold) continue;
      int best_class = 0;
      float best = data[5 * plane + k];
      for (int c = 1; c < p.num_classes; ++c) {
        const float v = data[(5 + c) * plane + k];
        if (v > best) {
          best = v;
          best_class = c;
        }
      }
      const float score = std::pow(obj, 0.6F) * std::pow(best, 0.4F);
      if (score < p.score_threshold) continue;
      const float cx = (static_cast<float>(gx) + std::tanh(data[plane + k])) / static_cast<float>(gw);
      const float cy = (static_cast<float>(gy) + std::tanh(data[2 * plane + k])) / static_cast<float>(gh);
      const float w = Sigmoid(data[3 * plane + k]);
      const float h = Sigmoid(data[4 * plane + k]);
      out.push_back({internal::FromCentre(cx * W, cy * H, w * W, h * H), best_class, score});
    }
  }
  return out;
}

Result<std::vector<Candidate>> DecodeYoloFastestV2(const Tensors& outputs, const DecodeParams& p) {
  if (p.anchors.size() != p.strides.size() || p.anchors.empty()) {
    return MakeError(ErrorCode::kInvalidArgument,
                     fmt::format("yolo-fastestv2 needs one anchor list per stride ({} strides, {} anchor lists)",
                                 p.strides.size(), p.anchors.size()))
        .WithField("anchors");
  }
  const int A = static_cast<int>(p.anchors[0].size());
  int expected_rows = 0;
  for (int s : p.strides) {
    expected_rows += internal::GridCells(p.input_width, s) * internal::GridCells(p.input_height, s);
  }
  cv::Mat rows;
  if (outputs.size() != 1 || !internal::AsRows(outputs[0], &rows) || rows.rows != expected_rows || rows.cols <= 5 * A) {
    return internal::ShapeError("yolo-fastestv2", fmt::format("one [{}, {} + C]", expected_rows, 5 * A), outputs);
  }
  if (rows.cols - 5 * A != p.num_classes) return internal::ClassCountError(rows.cols - 5 * A, p.num_classes);
  std::vector<Candidate> out;
  int r = 0;
  for (size_t level = 0; level < p.strides.size(); ++level) {
    const int s = p.strides[level];
    const auto fs = static_cast<float>(s);
    const int gw = internal::GridCells(p.input_width, s);
    const int gh = internal::GridCells(p.input_height, s);
    for (int gy = 0; gy < gh; ++gy) {
      for (int gx = 0; gx < gw; ++gx, ++r) {
        const float* row = rows.ptr<float>(r);
        float best = 0.0F;
        int best_class = -1;
        for (int a = 0; a < A && a < static_cast<int>(p.anchors[level].size()); ++a) {
          const float obj = row[4 * A + a];
          if (obj < p.score_threshold) continue;
          if (best_class < 0) best_class = ArgMax(row + 5 * A, p.num_classes, &best);
          const float score = obj * best;
          if (score < p.score_threshold) continue;
          const float* t = row + 4 * a;
          // YOLOv5 box: b_xy = (2 t - 0.5 + g) s, b_wh = (2 t)^2 anchor (t already sigmoid-ed).
          const float cx = (t[0] * 2.0F - 0.5F + static_cast<float>(gx)) * fs;
          const float cy = (t[1] * 2.0F - 0.5F + static_cast<float>(gy)) * fs;
          const float w = (t[2] * 2.0F) * (t[2] * 2.0F) * p.anchors[level][a][0];
          const float h = (t[3] * 2.0F) * (t[3] * 2.0F) * p.anchors[level][a][1];
          out.push_back({internal::FromCentre(cx, cy, w, h), best_class, score});
        }
      }
    }
  }
  return out;
}

}  // namespace semnav::perception
