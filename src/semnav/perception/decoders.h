#pragma once

// Output decoders of the YOLO-family layouts: pure functions from the network's output tensors
// (cv::Mat, as net.forward() returns them) to scored boxes in network-input pixels. They know no
// files and no OpenCV Net, so each one is tested on synthetic tensors with known boxes.
// Mapping back to the original image (undoing stretch / letterbox) and NMS come afterwards.
//
// Formulas follow each model's SOURCE.md in ../shared/models and the upstream papers/repositories:
// YOLOv3 (Redmon & Farhadi 2018, eq. for b_x = sigma(t_x) + c_x, done by OpenCV's Region layer),
// YOLOv5 / Yolo-FastestV2 (b = (2 sigma(t) - 0.5 + c) s, wh = (2 sigma(t))^2 anchor), YOLOX
// (Ge et al. 2021: cx = (t_x + g_x) s, w = exp(t_w) s), GFL / NanoDet / YOLOv8 (Li et al. 2020:
// each side is the expectation of a softmax distribution over bins, d = s * sum_i i p_i).

#include <array>
#include <opencv2/core.hpp>
#include <vector>

#include "semnav/core/error.h"

namespace semnav::perception {

// One scored box before NMS, in network-input pixels.
struct Candidate {
  cv::Rect2f box;       // x, y (top-left), width, height
  int class_index = 0;  // index into the model's class-name list
  float score = 0.0F;
};

struct DecodeParams {
  int input_width = 0;
  int input_height = 0;
  int num_classes = 0;         // names in the class-name file; checked against the tensor shapes
  float score_threshold = 0.3F;  // candidates with score >= threshold are kept
  std::vector<int> strides;    // per output level, in the order the layout documents
  std::vector<std::vector<std::array<float, 2>>> anchors;  // per level, (w, h) in input pixels
  int dfl_bins = 0;            // bins per side of a distribution (GFL) box
};

using Tensors = std::vector<cv::Mat>;

// darknet [yolo] outputs as OpenCV's Region layer leaves them: per level [N, 5 + C], rows
// [cx, cy, w, h, obj, obj * P(c)...], box normalised to the input. Score = max_c, class = argmax.
Result<std::vector<Candidate>> DecodeDarknet(const Tensors& outputs, const DecodeParams& params);

// YOLOv5 export (opset <= 12): one [1, N, 5 + C], rows [cx, cy, w, h (input px), obj, P(c)...],
// sigmoids applied in the graph. Score = obj * P(c).
Result<std::vector<Candidate>> DecodeYoloV5(const Tensors& outputs, const DecodeParams& params);

// YOLOX (decode_in_inference off): one [1, N, 5 + C], rows by level (strides, default 8, 16, 32),
// row-major cells; [tx, ty, tw, th, obj, cls...] with obj and cls sigmoid-ed. Score = obj * cls.
Result<std::vector<Candidate>> DecodeYolox(const Tensors& outputs, const DecodeParams& params);

// FastestDet: one [1, 5 + C, H/s, W/s]; ch 0 obj (sigmoid), 1..4 raw box, 5.. class softmax.
// score = obj^0.6 * cls^0.4; cx = (gx + tanh(tx)) / gw, w = sigmoid(tw), all relative to the input.
Result<std::vector<Candidate>> DecodeFastestDet(const Tensors& outputs, const DecodeParams& params);

// Yolo-FastestV2: one [sum_l cells_l, 5A + C] (A anchors per cell, levels in `strides` order);
// cols [A x (tx, ty, tw, th)], [A x obj], [C class softmax], all activated in the graph.
Result<std::vector<Candidate>> DecodeYoloFastestV2(const Tensors& outputs, const DecodeParams& params);

// NanoDet-m: per level a class map [N_l, C] (sigmoid) and a box map [N_l, 4 * bins] (logits of the
// left, top, right, bottom distributions). Outputs are matched by shape, never by name or order.
// Centre (g s + (s - 1) / 2); box clipped to the input.
Result<std::vector<Candidate>> DecodeNanoDet(const Tensors& outputs, const DecodeParams& params);

// YOLOv8 (anchor-free, no objectness). Either the raw head of a graph cut before the decoding
// (OpenCV 4.6 cannot load the full head): per level [1, 4 * bins + C, H/s, W/s] (or separate
// [1, 4 * bins, h, w] and [1, C, h, w]), class logits; centre (g + 0.5) s, DFL sides; or an
// already decoded [1, 4 + C, N] / [1, N, 4 + C] with [cx, cy, w, h, P(c)...].
Result<std::vector<Candidate>> DecodeYoloV8(const Tensors& outputs, const DecodeParams& params);

// YOLOv10 (NMS-free): one [1, N, 6], rows [x1, y1, x2, y2, score, class] in input pixels.
Result<std::vector<Candidate>> DecodeYoloV10(const Tensors& outputs, const DecodeParams& params);

}  // namespace semnav::perception
