#include "semnav/perception/internal/load_errors.h"

#include <fmt/format.h>

#include <algorithm>

namespace semnav::perception::internal {
namespace {

bool Contains(std::string_view haystack, std::string_view needle) {
  return haystack.find(needle) != std::string_view::npos;
}

// One line from a cv::Exception text. The ONNX importer nests the layer's error under a
// "> Node [Split@ai.onnx]:(onnx_node!/model.24/Split) parse error: OpenCV(...) x.cpp:274: error:
// (-215:Assertion failed) <what> in function ..." line: keep the node and the innermost <what>.
std::string FirstLine(std::string_view message) {
  std::string_view node;
  if (const auto n = message.find("> Node ["); n != std::string_view::npos) {
    node = message.substr(n + 2);
    node = node.substr(0, std::min(node.find(" parse error"), node.find('\n')));
  }
  std::string_view s = message;
  if (const auto e = s.rfind("error: "); e != std::string_view::npos) s.remove_prefix(e + 7);
  s = s.substr(0, s.find('\n'));
  if (const auto f = s.find(" in function"); f != std::string_view::npos) s = s.substr(0, f);
  return node.empty() ? std::string(s) : fmt::format("{}: {}", node, s);
}

}  // namespace

OnnxOperators ScanOnnxOperators(std::string_view bytes) {
  OnnxOperators ops;
  ops.qlinear = Contains(bytes, "QLinearConv") || Contains(bytes, "QLinearMatMul");
  ops.quantize_dequantize = Contains(bytes, "DequantizeLinear") || Contains(bytes, "QuantizeLinear");
  ops.dynamic_quantize =
      Contains(bytes, "DynamicQuantizeLinear") || Contains(bytes, "ConvInteger") || Contains(bytes, "MatMulInteger");
  ops.split = Contains(bytes, "Split");
  return ops;
}

Error ExplainLoadFailure(std::string_view layout, const OnnxOperators& ops, std::string_view opencv_message,
                         const std::filesystem::path& model) {
  std::string what;
  if (ops.dynamic_quantize) {
    what = "dynamically quantised int8 (DynamicQuantizeLinear / ConvInteger) does not load in OpenCV 4.6; use the "
           "fp32 model, or a static int8 export in QOperator form (QLinearConv ...)";
  } else if (ops.quantize_dequantize && !ops.qlinear) {
    what = "int8 in QDQ form (QuantizeLinear/DequantizeLinear around float ops) does not load in OpenCV 4.6; "
           "re-quantise in QOperator form (onnxruntime quantize_static with quant_format=QOperator: QLinearConv "
           "...) or use the fp32 model";
  } else if (layout == "yolov8") {
    what = "a YOLOv8 ONNX with its full decoding head does not load in OpenCV 4.6 (ultralytics issue 1277); cut "
           "the graph before the head so the outputs are the raw per-level maps [1, 64 + C, H/s, W/s], and keep "
           "layout yolov8 (semnav decodes the DFL outputs in C++)";
  } else if (Contains(opencv_message, "Split") || (layout == "yolov5" && ops.split)) {
    what = "an ONNX above opset 12 with an unequal Split does not load in OpenCV 4.6 (YOLOv5 exports); re-export "
           "with opset 12 (export.py --opset 12) or rewrite the Split as Slices";
  } else {
    what = "OpenCV 4.6 DNN cannot load this model";
  }
  return MakeError(ErrorCode::kUnsupported, fmt::format("{} (OpenCV: {})", what, FirstLine(opencv_message)))
      .WithFile(model.string());
}

}  // namespace semnav::perception::internal
