#include "semnav/perception/internal/darknet_check.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <vector>

#include "semnav/core/atomic_file.h"
#include "semnav/core/testing/shared_data.h"
#include "semnav/perception/internal/load_errors.h"

namespace semnav::perception::internal {
namespace {

// conv 3 -> 4 (3x3, batch norm): 4 * 4 + 4 * 3 * 9 = 124; conv 4 -> 2 (1x1, bias): 2 + 2 * 4 = 10;
// route -1,-2 -> 2 + 4 = 6 channels; conv 6 -> 1 grouped? no: 1 + 6 = 7; yolo: 0. Total 141.
constexpr const char* kCfg = R"([net]
channels=3
[convolutional]
batch_normalize=1
filters=4
size=3
[convolutional]
filters=2
size=1   # comment
[route]
layers = -1, -2
[convolutional]
filters=1
size=1
[yolo]
classes=80
)";

TEST(DarknetCheckTest, CountsConvolutionParametersThroughRoutes) {
  auto count = DarknetParameterCount(kCfg, "t.cfg");
  ASSERT_TRUE(count.ok()) << count.error().ToString();
  ASSERT_TRUE(count->has_value());
  EXPECT_EQ(**count, 141);
}

TEST(DarknetCheckTest, GroupedConvolutionDividesInputChannels) {
  // Depthwise 3x3 on 8 channels (groups 8): 8 * 1 * 9 + 8 biases = 80.
  auto count = DarknetParameterCount("[net]\nchannels=8\n[convolutional]\nfilters=8\ngroups=8\nsize=3\n", "t.cfg");
  ASSERT_TRUE(count.ok());
  EXPECT_EQ(**count, 80);
}

TEST(DarknetCheckTest, UnknownLayerMeansNoCheckAndBadCfgIsAnError) {
  auto unknown = DarknetParameterCount("[net]\n[lstm]\n", "t.cfg");
  ASSERT_TRUE(unknown.ok());
  EXPECT_FALSE(unknown->has_value());
  EXPECT_FALSE(DarknetParameterCount("[convolutional]\n", "t.cfg").ok());
  EXPECT_FALSE(DarknetParameterCount("[net]\n[route]\nlayers=-5\n", "t.cfg").ok());
}

void WriteWeights(const std::filesystem::path& path, int floats) {
  std::ofstream out(path, std::ios::binary);
  const std::int32_t header[3] = {0, 2, 0};
  const std::uint64_t seen = 0;
  out.write(reinterpret_cast<const char*>(header), sizeof(header));
  out.write(reinterpret_cast<const char*>(&seen), sizeof(seen));
  const std::vector<float> values(static_cast<size_t>(floats), 0.5F);
  out.write(reinterpret_cast<const char*>(values.data()), static_cast<std::streamsize>(values.size() * 4));
}

TEST(DarknetCheckTest, WeightsFileMustHoldExactlyTheCfgParameters) {
  semnav::testing::TemporaryDirectory dir;
  const auto cfg = dir.path() / "t.cfg";
  ASSERT_TRUE(WriteFileAtomically(cfg, kCfg).ok());
  WriteWeights(dir.path() / "good.weights", 141);
  WriteWeights(dir.path() / "bad.weights", 150);
  EXPECT_TRUE(CheckDarknetWeights(cfg, dir.path() / "good.weights").ok());
  const Status bad = CheckDarknetWeights(cfg, dir.path() / "bad.weights");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("do not match"), std::string::npos);
  EXPECT_EQ(DarknetHeaderBytes(0, 1), 16);
  EXPECT_EQ(DarknetHeaderBytes(0, 2), 20);
}

TEST(DarknetCheckTest, SharedModelsMatchTheirOwnCfgOnly) {
  SEMNAV_REQUIRE_SHARED_DATA(shared);
  const auto m = shared / "models";
  const auto fastest = m / "yolo-fastest-1.1" / "yolo-fastest-1.1.cfg";
  EXPECT_TRUE(CheckDarknetWeights(fastest, m / "yolo-fastest-1.1" / "yolo-fastest-1.1.weights").ok());
  EXPECT_TRUE(CheckDarknetWeights(m / "mobilenetv2-yolov3-nano-coco" / "MobileNetV2-YOLOv3-Nano-coco.cfg",
                                  m / "mobilenetv2-yolov3-nano-coco" / "MobileNetV2-YOLOv3-Nano-coco.weights")
                  .ok());
  // OpenCV 4.6 itself accepts both of these pairs and runs a garbage network.
  EXPECT_FALSE(CheckDarknetWeights(fastest, m / "yolo-fastest-1.1-body" / "yolo-fastest-1.1_body.weights").ok());
  EXPECT_FALSE(CheckDarknetWeights(fastest, m / "yolo-fastest-1.1-xl" / "yolo-fastest-1.1-xl.weights").ok());
}

TEST(LoadErrorsTest, ScanFindsOperatorNamesInOnnxBytes) {
  // Bytes as protobuf stores node op_types: length-prefixed strings among binary fields.
  constexpr char kBytes[] = "\x08\x01\x0eQuantizeLinear\x12\x00\x10" "DequantizeLinear";
  const OnnxOperators qdq = ScanOnnxOperators(std::string_view(kBytes, sizeof(kBytes) - 1));
  EXPECT_TRUE(qdq.quantize_dequantize);
  EXPECT_FALSE(qdq.qlinear);
  const OnnxOperators qop = ScanOnnxOperators("..QuantizeLinear..QLinearConv..DequantizeLinear");
  EXPECT_TRUE(qop.qlinear);
  EXPECT_TRUE(ScanOnnxOperators("xxDynamicQuantizeLinearxx").dynamic_quantize);
  EXPECT_TRUE(ScanOnnxOperators("..Split..").split);
}

TEST(LoadErrorsTest, EachDocumentedLimitGetsItsAdvice) {
  const std::string cv =
      "OpenCV(4.6.0) onnx_importer.cpp:1: error: (-2:Unspecified error) Blob x not found in function 'f'";
  OnnxOperators qdq;
  qdq.quantize_dequantize = true;
  EXPECT_NE(ExplainLoadFailure("nanodet", qdq, cv, "m.onnx").message.find("QOperator"), std::string::npos);
  OnnxOperators dynamic;
  dynamic.dynamic_quantize = true;
  EXPECT_NE(ExplainLoadFailure("yolov8", dynamic, cv, "m.onnx").message.find("DynamicQuantizeLinear"),
            std::string::npos);
  const Error v8 = ExplainLoadFailure("yolov8", {}, cv, "m.onnx");
  EXPECT_NE(v8.message.find("cut the graph before the head"), std::string::npos);
  EXPECT_NE(v8.message.find("Blob x not found"), std::string::npos) << v8.message;
  EXPECT_EQ(v8.message.find("in function"), std::string::npos) << v8.message;
  OnnxOperators split;
  split.split = true;
  EXPECT_NE(ExplainLoadFailure("yolov5", split, cv, "m.onnx").message.find("opset 12"), std::string::npos);
  EXPECT_NE(ExplainLoadFailure("yolox", {}, "error: Split: unequal", "m.onnx").message.find("opset 12"),
            std::string::npos);
  // The nested form the ONNX importer throws for a YOLOv5 opset-13 export (ultralytics/yolov5 #10665).
  const std::string nested =
      "OpenCV(4.6.0) onnx_importer.cpp:1073: error: (-2:Unspecified error) in function 'handleNode'\n> Node "
      "[Split@ai.onnx]:(onnx_node!/model.24/Split) parse error: OpenCV(4.6.0) slice_layer.cpp:274: error: "
      "(-215:Assertion failed) splits > 0 && inpShape[axis_rw] % splits == 0 in function 'getMemoryShapes'\n";
  const Error v5 = ExplainLoadFailure("yolov5", {}, nested, "v5.onnx");
  EXPECT_NE(v5.message.find("opset 12"), std::string::npos) << v5.message;
  EXPECT_NE(v5.message.find("Node [Split@ai.onnx]:(onnx_node!/model.24/Split): (-215:Assertion failed) splits > 0"),
            std::string::npos) << v5.message;
  EXPECT_EQ(v5.message.find('\n'), std::string::npos);
  const Error generic = ExplainLoadFailure("yolox", {}, cv, "m.onnx");
  EXPECT_EQ(generic.code, ErrorCode::kUnsupported);
  EXPECT_EQ(generic.file, "m.onnx");
  EXPECT_EQ(generic.ToString().find('\n'), std::string::npos);
}

}  // namespace
}  // namespace semnav::perception::internal
