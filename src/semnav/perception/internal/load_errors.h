#pragma once

// Turns "OpenCV could not load this model" into an error that says which documented OpenCV 4.6
// limit it is and what to do (shared/ENVIRONMENT.md, "OpenCV 4.6 DNN facts").

#include <filesystem>
#include <string>
#include <string_view>

#include "semnav/core/error.h"

namespace semnav::perception::internal {

// Operator kinds found in an ONNX file's bytes. ONNX stores each node's op_type as a plain string,
// so a substring scan finds them without a protobuf parser.
struct OnnxOperators {
  bool qlinear = false;        // QLinearConv / QLinearMatMul: int8 in QOperator form (works)
  bool quantize_dequantize = false;  // QuantizeLinear / DequantizeLinear nodes
  bool dynamic_quantize = false;     // DynamicQuantizeLinear / ConvInteger / MatMulInteger
  bool split = false;
};
OnnxOperators ScanOnnxOperators(std::string_view model_bytes);

// The error for a model cv::dnn::readNet refused. `opencv_message` is the cv::Exception text.
Error ExplainLoadFailure(std::string_view layout, const OnnxOperators& ops, std::string_view opencv_message,
                         const std::filesystem::path& model);

}  // namespace semnav::perception::internal
