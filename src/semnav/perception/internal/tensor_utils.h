#pragma once

// Small helpers shared by the decoders: shape checks with readable errors and the activations.

#include <cmath>
#include <opencv2/core.hpp>
#include <string>
#include <string_view>

#include "semnav/core/error.h"
#include "semnav/perception/decoders.h"

namespace semnav::perception::internal {

// "[1, 3549, 85]".
std::string ShapeString(const cv::Mat& m);

// Views a float tensor whose last dimension is the row length as a rows x cols matrix (no copy).
// False if it is not a continuous CV_32F tensor of >= 2 dims.
bool AsRows(const cv::Mat& tensor, cv::Mat* rows_view);

Error ShapeError(std::string_view layout, std::string_view expected, const Tensors& outputs);

// The one error a wrong names file gives: says both counts.
Error ClassCountError(int model_classes, int names_in_file);

inline float Sigmoid(float x) { return 1.0F / (1.0F + std::exp(-x)); }

// Expectation of the softmax distribution over `bins` logits (GFL, Li et al. 2020, eq. 5):
// sum_i i * softmax(logits)_i, in units of the stride.
float DistributionExpectation(const float* logits, int bins);

// Index and value of the largest of n values.
inline int ArgMax(const float* values, int n, float* best) {
  int index = 0;
  float top = values[0];
  for (int i = 1; i < n; ++i) {
    if (values[i] > top) {
      top = values[i];
      index = i;
    }
  }
  *best = top;
  return index;
}

// Cells of the grid of one level: ceil(size / stride), as NanoDet and YOLOX lay them out.
inline int GridCells(int size, int stride) { return (size + stride - 1) / stride; }

inline cv::Rect2f FromCorners(float x1, float y1, float x2, float y2) { return {x1, y1, x2 - x1, y2 - y1}; }
inline cv::Rect2f FromCentre(float cx, float cy, float w, float h) { return {cx - 0.5F * w, cy - 0.5F * h, w, h}; }

}  // namespace semnav::perception::internal
