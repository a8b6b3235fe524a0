// Decoders whose output is a list of rows, one per candidate box: darknet, YOLOv5, YOLOX, YOLOv10.

#include <fmt/format.h>

#include <cmath>

#include "semnav/perception/decoders.h"
#include "semnav/perception/internal/tensor_utils.h"

namespace semnav::perception {

using internal::ArgMax;

Result<std::vector<Candidate>> DecodeDarknet(const Tensors& outputs, const DecodeParams& p) {
  std::vector<Candidate> out;
  if (outputs.empty()) return internal::ShapeError("darknet", "one [N, 5 + C] per [yolo] layer", outputs);
  const auto W = static_cast<float>(p.input_width);
  const auto H = static_cast<float>(p.input_height);
  for (const cv::Mat& level : outputs) {
    cv::Mat rows;
    if (!internal::AsRows(level, &rows) || rows.cols < 6) {
      return internal::ShapeError("darknet", "one [N, 5 + C] per [yolo] layer", outputs);
    }
    if (rows.cols - 5 != p.num_classes) return internal::ClassCountError(rows.cols - 5, p.num_classes);
    for (int r = 0; r < rows.rows; ++r) {
      const float* row = rows.ptr<float>(r);
      // OpenCV's Region layer already multiplied objectness in: score_c = obj * P(c).
      if (row[4] < p.score_threshold) continue;
      float score = 0.0F;
      const int c = ArgMax(row + 5, p.num_classes, &score);
      if (score < p.score_threshold) continue;
      out.push_back({internal::FromCentre(row[0] * W, row[1] * H, row[2] * W, row[3] * H), c, score});
    }
  }
  return out;
}

Result<std::vector<Candidate>> DecodeYoloV5(const Tensors& outputs, const DecodeParams& p) {
  cv::Mat rows;
  if (outputs.size() != 1 || !internal::AsRows(outputs[0], &rows) || rows.cols < 6) {
    return internal::ShapeError("yolov5", "one [1, N, 5 + C]", outputs);
  }
  if (rows.cols - 5 != p.num_classes) return internal::ClassCountError(rows.cols - 5, p.num_classes);
  std::vector<Candidate> out;
  for (int r = 0; r < rows.rows; ++r) {
    const float* row = rows.ptr<float>(r);
    const float obj = row[4];
    if (obj < p.score_threshold) continue;  // score = obj * P(c) <= obj
    float best = 0.0F;
    const int c = ArgMax(row + 5, p.num_classes, &best);
    const float score = obj * best;
    if (score < p.score_threshold) continue;
    out.push_back({internal::FromCentre(row[0], row[1], row[2], row[3]), c, score});
  }
  return out;
}

Result<std::vector<Candidate>> DecodeYolox(const Tensors& outputs, const DecodeParams& p) {
  int expected_rows = 0;
  for (int s : p.strides) {
    expected_rows += internal::GridCells(p.input_width, s) * internal::GridCells(p.input_height, s);
  }
  cv::Mat rows;
  if (outputs.size() != 1 || !internal::AsRows(outputs[0], &rows) || rows.cols < 6 || rows.rows != expected_rows) {
    return internal::ShapeError(
        "yolox", fmt::format("one [1, {}, 5 + C] for {}x{} input", expected_rows, p.input_width, p.input_height),
        outputs);
  }
  if (rows.cols - 5 != p.num_classes) return internal::ClassCountError(rows.cols - 5, p.num_classes);
  std::vector<Candidate> out;
  int r = 0;
  for (int s : p.strides) {
    const int gw = internal::GridCells(p.input_width, s);
    const int gh = internal::GridCells(p.input_height, s);
    const auto fs = static_cast<float>(s);
    for (int gy = 0; gy < gh; ++gy) {
      for (int gx = 0; gx < gw; ++gx, ++r) {
        const float* row = rows.ptr<float>(r);
        if (row[4] < p.score_threshold) continue;
        float best = 0.0F;
        const int c = ArgMax(row + 5, p.num_classes, &best);
        const float score = row[4] * best;
        if (score < p.score_threshold) continue;
        const float cx = (row[0] + static_cast<float>(gx)) * fs;
        const float cy = (row[1] + static_cast<float>(gy)) * fs;
        out.push_back({internal::FromCentre(cx, cy, std::exp(row[2]) * fs, std::exp(row[3]) * fs), c, score});
      }
    }
  }
  return out;
}

Result<std::vector<Candidate>> DecodeYoloV10(const Tensors& outputs, const DecodeParams& p) {
  cv::Mat rows;
  if (outputs.size() != 1 || !internal::AsRows(outputs[0], &rows) || rows.cols != 6) {
    return internal::ShapeError("yolov10", "one [1, N, 6] of [x1, y1, x2, y2, score, class]", outputs);
  }
  std::vector<Candidate> out;
  for (int r = 0; r < rows.rows; ++r) {
    const float* row = rows.ptr<float>(r);
    if (row[4] < p.score_threshold) continue;
    const int c = static_cast<int>(std::lround(row[5]));
    if (c < 0 || c >= p.num_classes) {
      return MakeError(ErrorCode::kInvalidArgument,
                       fmt::format("yolov10 output row {} has class {}, but the class-name file has {} names", r, c,
                                   p.num_classes))
          .WithField("class_names");
    }
    out.push_back({internal::FromCorners(row[0], row[1], row[2], row[3]), c, row[4]});
  }
  return out;
}

}  // namespace semnav::perception
