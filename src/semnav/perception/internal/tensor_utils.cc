#include "semnav/perception/internal/tensor_utils.h"

#include <fmt/format.h>

#include <algorithm>
#include <vector>

namespace semnav::perception::internal {

std::string ShapeString(const cv::Mat& m) {
  std::string s = "[";
  for (int d = 0; d < m.dims; ++d) s += fmt::format("{}{}", d == 0 ? "" : ", ", m.size[d]);
  return s + "]";
}

bool AsRows(const cv::Mat& tensor, cv::Mat* rows_view) {
  if (tensor.empty() || tensor.depth() != CV_32F || tensor.channels() != 1 || !tensor.isContinuous() ||
      tensor.dims < 2) {
    return false;
  }
  const int cols = tensor.size[tensor.dims - 1];
  const int rows = static_cast<int>(tensor.total() / static_cast<size_t>(cols));
  *rows_view = cv::Mat(rows, cols, CV_32F, const_cast<uchar*>(tensor.data));  // NOLINT: read-only view
  return true;
}

Error ShapeError(std::string_view layout, std::string_view expected, const Tensors& outputs) {
  std::vector<std::string> shapes;
  shapes.reserve(outputs.size());
  for (const cv::Mat& m : outputs) shapes.push_back(ShapeString(m));
  return MakeError(ErrorCode::kUnsupported,
                   fmt::format("layout '{}' expects {}, but the model gives {} output(s): {}; check the card's "
                               "layout and input size",
                               layout, expected, outputs.size(), fmt::join(shapes, " ")));
}

Error ClassCountError(int model_classes, int names_in_file) {
  return MakeError(ErrorCode::kInvalidArgument,
                   fmt::format("the class-name file has {} names but the model outputs {} classes", names_in_file,
                               model_classes))
      .WithField("class_names");
}

float DistributionExpectation(const float* logits, int bins) {
  const float top = *std::max_element(logits, logits + bins);
  float sum = 0.0F;
  float weighted = 0.0F;
  for (int i = 0; i < bins; ++i) {
    const float e = std::exp(logits[i] - top);
    sum += e;
    weighted += static_cast<float>(i) * e;
  }
  return weighted / sum;
}

}  // namespace semnav::perception::internal
