// Each layout's decoder on a synthetic output tensor with known boxes: the expected boxes come from
// the layout's formula worked by hand (comments), not from running the decoder.

#include "semnav/perception/decoders.h"

#include <gtest/gtest.h>

#include <cmath>

#include "semnav/perception/decoder_registry.h"

namespace semnav::perception {
namespace {

cv::Mat Zeros(std::vector<int> shape) { return cv::Mat(shape, CV_32F, cv::Scalar(0)); }

void ExpectBox(const Candidate& c, float x, float y, float w, float h, float tolerance = 1e-3F) {
  EXPECT_NEAR(c.box.x, x, tolerance);
  EXPECT_NEAR(c.box.y, y, tolerance);
  EXPECT_NEAR(c.box.width, w, tolerance);
  EXPECT_NEAR(c.box.height, h, tolerance);
}

DecodeParams Params(int size, int classes, std::vector<int> strides = {}) {
  DecodeParams p;
  p.input_width = size;
  p.input_height = size;
  p.num_classes = classes;
  p.score_threshold = 0.3F;
  p.strides = std::move(strides);
  return p;
}

TEST(DecodersTest, DarknetRowsAreNormalisedCentreBoxes) {
  cv::Mat level0 = Zeros({3, 5 + 4});
  cv::Mat level1 = Zeros({2, 5 + 4});
  // cx 0.5, cy 0.25, w 0.2, h 0.1 of a 320 input -> centre (160, 80), 64 x 32 -> top-left (128, 64).
  float* row = level1.ptr<float>(1);
  row[0] = 0.5F, row[1] = 0.25F, row[2] = 0.2F, row[3] = 0.1F, row[4] = 0.9F, row[5 + 2] = 0.8F, row[5 + 1] = 0.4F;
  level0.ptr<float>(0)[4] = 0.9F;  // objectness but every class score 0 (zeroed below 0.2): no box
  level0.ptr<float>(0)[5] = 0.1F;
  auto out = DecodeDarknet({level0, level1}, Params(320, 4));
  ASSERT_TRUE(out.ok()) << out.error().ToString();
  ASSERT_EQ(out->size(), 1U);
  EXPECT_EQ((*out)[0].class_index, 2);
  EXPECT_FLOAT_EQ((*out)[0].score, 0.8F);
  ExpectBox((*out)[0], 128, 64, 64, 32);
}

TEST(DecodersTest, DarknetClassCountMismatchNamesBothCounts) {
  auto out = DecodeDarknet({Zeros({3, 85})}, Params(320, 79));
  ASSERT_FALSE(out.ok());
  EXPECT_EQ(out.error().field, "class_names");
  EXPECT_NE(out.error().message.find("79 names"), std::string::npos) << out.error().message;
  EXPECT_NE(out.error().message.find("80 classes"), std::string::npos) << out.error().message;
}

TEST(DecodersTest, YoloV5ScoreIsObjectnessTimesClass) {
  cv::Mat t = Zeros({1, 4, 5 + 3});
  float* row = t.ptr<float>() + 2 * 8;
  row[0] = 100, row[1] = 50, row[2] = 40, row[3] = 20, row[4] = 0.8F, row[5 + 1] = 0.5F;  // 0.4
  float* weak = t.ptr<float>() + 3 * 8;
  weak[4] = 0.5F, weak[5] = 0.5F;  // 0.25 < 0.3
  auto out = DecodeYoloV5({t}, Params(320, 3));
  ASSERT_TRUE(out.ok()) << out.error().ToString();
  ASSERT_EQ(out->size(), 1U);
  EXPECT_EQ((*out)[0].class_index, 1);
  EXPECT_NEAR((*out)[0].score, 0.4F, 1e-6);
  ExpectBox((*out)[0], 80, 40, 40, 20);
}

TEST(DecodersTest, YoloxDecodesGridOffsetsAndExpSizes) {
  // 64 x 64 input, strides 8, 16, 32 -> 64 + 16 + 4 = 84 rows. Cell (gx 1, gy 2) of stride 16 is row
  // 64 + 2 * 4 + 1 = 73: cx = (0.5 + 1) 16 = 24, cy = (0.25 + 2) 16 = 36, w = e^ln2 16 = 32, h = 16.
  cv::Mat t = Zeros({1, 84, 5 + 2});
  float* row = t.ptr<float>() + 73 * 7;
  row[0] = 0.5F, row[1] = 0.25F, row[2] = std::log(2.0F), row[3] = 0.0F, row[4] = 0.9F, row[5 + 1] = 0.5F;
  auto out = DecodeYolox({t}, Params(64, 2, {8, 16, 32}));
  ASSERT_TRUE(out.ok()) << out.error().ToString();
  ASSERT_EQ(out->size(), 1U);
  EXPECT_EQ((*out)[0].class_index, 1);
  EXPECT_NEAR((*out)[0].score, 0.45F, 1e-6);
  ExpectBox((*out)[0], 24 - 16, 36 - 8, 32, 16);
}

TEST(DecodersTest, YoloxWrongRowCountIsAShapeError) {
  auto out = DecodeYolox({Zeros({1, 80, 7})}, Params(64, 2, {8, 16, 32}));
  ASSERT_FALSE(out.ok());
  EXPECT_NE(out.error().message.find("yolox"), std::string::npos);
  EXPECT_NE(out.error().message.find("[1, 80, 7]"), std::string::npos) << out.error().message;
}

TEST(DecodersTest, FastestDetCombinesObjectnessAndClassByPowers) {
  // 64 x 64 input, 4 x 4 grid. Cell (gx 1, gy 2): tanh(0) = 0 -> cx = 1/4 * 64 = 16, cy = 2/4 * 64 = 32;
  // sigmoid(0) = 0.5 -> w = h = 32. score = 0.8^0.6 * 0.9^0.4.
  cv::Mat t = Zeros({1, 5 + 3, 4, 4});
  const int k = 2 * 4 + 1;
  auto at = [&](int c) -> float& { return t.ptr<float>()[c * 16 + k]; };
  at(0) = 0.8F;
  at(5 + 2) = 0.9F;
  at(5 + 0) = 0.1F;
  auto out = DecodeFastestDet({t}, Params(64, 3));
  ASSERT_TRUE(out.ok()) << out.error().ToString();
  ASSERT_EQ(out->size(), 1U);
  EXPECT_EQ((*out)[0].class_index, 2);
  EXPECT_NEAR((*out)[0].score, std::pow(0.8F, 0.6F) * std::pow(0.9F, 0.4F), 1e-5);
  ExpectBox((*out)[0], 0, 16, 32, 32);
}

TEST(DecodersTest, YoloFastestV2UsesYoloV5AnchorFormula) {
  // 64 x 64 input, strides 16 (4 x 4 = 16 rows) then 32 (2 x 2 = 4 rows); 2 anchors per cell.
  // Row 16 + 0 * 2 + 1 = 17 is cell (1, 0) of stride 32; anchor 1 = (40, 20); t = 0.5 everywhere:
  // cx = (1 - 0.5 + 1) 32 = 48, cy = (1 - 0.5 + 0) 32 = 16, w = (2 * 0.5)^2 40 = 40, h = 20.
  DecodeParams p = Params(64, 3, {16, 32});
  p.anchors = {{{10, 10}, {20, 20}}, {{30, 30}, {40, 20}}};
  cv::Mat t = Zeros({20, 5 * 2 + 3});
  float* row = t.ptr<float>(17);
  for (int i = 4; i < 8; ++i) row[i] = 0.5F;  // anchor 1's box
  row[8 + 1] = 0.9F;                          // anchor 1's objectness
  row[10 + 0] = 0.7F;                         // class 0
  auto out = DecodeYoloFastestV2({t}, p);
  ASSERT_TRUE(out.ok()) << out.error().ToString();
  ASSERT_EQ(out->size(), 1U);
  EXPECT_EQ((*out)[0].class_index, 0);
  EXPECT_NEAR((*out)[0].score, 0.63F, 1e-6);
  ExpectBox((*out)[0], 48 - 20, 16 - 10, 40, 20);
}

// Logits that put (almost) all probability on bin `i`.
void OneHot(float* logits, int bins, int i) {
  for (int b = 0; b < bins; ++b) logits[b] = b == i ? 30.0F : 0.0F;
}

TEST(DecodersTest, NanoDetFindsOutputsByShapeAndTakesDistributionExpectation) {
  // 32 x 32 input, strides 8, 16, 32 -> 16, 4 and 1 cells. Cell 5 of stride 8 is (gx 1, gy 1): centre
  // 1 * 8 + 3.5 = 11.5. Sides (l, t, r, b) = bins (1, 1, 2, 0) x 8 -> box (3.5, 3.5) - (27.5, 11.5).
  DecodeParams p = Params(32, 2, {8, 16, 32});
  p.dfl_bins = 8;
  Tensors outputs = {Zeros({1, 4, 32}), Zeros({16, 2}), Zeros({1, 1, 2}), Zeros({16, 32}), Zeros({4, 2}),
                     Zeros({1, 32})};  // box/class maps of the three levels, shuffled
  outputs[1].ptr<float>(5)[1] = 0.7F;
  float* box = outputs[3].ptr<float>(5);
  OneHot(box, 8, 1), OneHot(box + 8, 8, 1), OneHot(box + 16, 8, 2), OneHot(box + 24, 8, 0);
  auto out = DecodeNanoDet(outputs, p);
  ASSERT_TRUE(out.ok()) << out.error().ToString();
  ASSERT_EQ(out->size(), 1U);
  EXPECT_EQ((*out)[0].class_index, 1);
  EXPECT_FLOAT_EQ((*out)[0].score, 0.7F);
  ExpectBox((*out)[0], 3.5F, 3.5F, 24, 8, 1e-4F);
}

TEST(DecodersTest, NanoDetWrongClassCountIsReported) {
  DecodeParams p = Params(32, 3, {8, 16, 32});
  p.dfl_bins = 8;
  auto out = DecodeNanoDet({Zeros({16, 2}), Zeros({16, 32}), Zeros({4, 2}), Zeros({4, 32}), Zeros({1, 2}),
                            Zeros({1, 32})}, p);
  ASSERT_FALSE(out.ok());
  EXPECT_EQ(out.error().field, "class_names");
}

// YOLOv8 raw head, 64 x 64 input: stride 16 cell (gx 2, gy 1) has centre (2.5, 1.5) * 16 = (40, 24);
// every side's distribution on bin 1 -> 16 px -> box (24, 8) - (56, 40). Class 1 logit 2 -> sigmoid.
void FillV8Cell(float* box_base, float* cls_base, int plane, int k) {
  for (int side = 0; side < 4; ++side) {
    for (int b = 0; b < 16; ++b) box_base[(side * 16 + b) * plane + k] = b == 1 ? 30.0F : 0.0F;
  }
  for (int c = 0; c < 3; ++c) cls_base[c * plane + k] = c == 1 ? 2.0F : -5.0F;
}

Tensors V8Levels(int classes) {
  Tensors t;
  for (int g : {8, 4, 2}) {
    t.push_back(Zeros({1, 64 + classes, g, g}));
    t.back().setTo(-10.0F);  // background: every class logit very low
  }
  return t;
}

TEST(DecodersTest, YoloV8RawDflHeadIsDecodedInCpp) {
  DecodeParams p = Params(64, 3);
  p.dfl_bins = 16;
  Tensors levels = V8Levels(3);
  float* data = levels[1].ptr<float>();
  FillV8Cell(data, data + 64 * 16, 16, 1 * 4 + 2);
  auto out = DecodeYoloV8(levels, p);
  ASSERT_TRUE(out.ok()) << out.error().ToString();
  ASSERT_EQ(out->size(), 1U);
  EXPECT_EQ((*out)[0].class_index, 1);
  EXPECT_NEAR((*out)[0].score, 1.0F / (1.0F + std::exp(-2.0F)), 1e-5);
  ExpectBox((*out)[0], 24, 8, 32, 32, 1e-4F);
}

TEST(DecodersTest, YoloV8SeparateBoxAndClassMaps) {
  DecodeParams p = Params(64, 3);
  p.dfl_bins = 16;
  cv::Mat box = Zeros({1, 64, 4, 4});
  cv::Mat cls = Zeros({1, 3, 4, 4});
  cls.setTo(-10.0F);
  FillV8Cell(box.ptr<float>(), cls.ptr<float>(), 16, 1 * 4 + 2);
  auto out = DecodeYoloV8({cls, box}, p);
  ASSERT_TRUE(out.ok()) << out.error().ToString();
  ASSERT_EQ(out->size(), 1U);
  ExpectBox((*out)[0], 24, 8, 32, 32, 1e-4F);
}

TEST(DecodersTest, YoloV8DecodedChannelsFirst) {
  // [1, 4 + C, N] as ultralytics exports it: column n holds cx, cy, w, h, P(c).
  cv::Mat t = Zeros({1, 4 + 2, 5});
  auto at = [&](int ch, int n) -> float& { return t.ptr<float>()[ch * 5 + n]; };
  at(0, 3) = 50, at(1, 3) = 60, at(2, 3) = 20, at(3, 3) = 10, at(4 + 1, 3) = 0.6F;
  DecodeParams p = Params(640, 2);
  p.dfl_bins = 16;
  auto out = DecodeYoloV8({t}, p);
  ASSERT_TRUE(out.ok()) << out.error().ToString();
  ASSERT_EQ(out->size(), 1U);
  EXPECT_EQ((*out)[0].class_index, 1);
  ExpectBox((*out)[0], 40, 55, 20, 10);
}

TEST(DecodersTest, YoloV10RowsAreCornersScoreAndClass) {
  cv::Mat t = Zeros({1, 3, 6});
  float* row = t.ptr<float>() + 6;
  row[0] = 10, row[1] = 20, row[2] = 110, row[3] = 70, row[4] = 0.9F, row[5] = 2;
  auto out = DecodeYoloV10({t}, Params(640, 3));
  ASSERT_TRUE(out.ok()) << out.error().ToString();
  ASSERT_EQ(out->size(), 1U);
  EXPECT_EQ((*out)[0].class_index, 2);
  ExpectBox((*out)[0], 10, 20, 100, 50);
  EXPECT_FALSE(FindLayout("yolov10")->needs_nms);
  row[5] = 7;  // a class the names file does not have
  EXPECT_FALSE(DecodeYoloV10({t}, Params(640, 3)).ok());
}

TEST(DecoderRegistryTest, EveryLayoutIsRegisteredWithItsDefaults) {
  for (const char* name :
       {"darknet", "yolox", "nanodet", "fastestdet", "yolo-fastestv2", "yolov5", "yolov8", "yolov10"}) {
    const LayoutInfo* layout = FindLayout(name);
    ASSERT_NE(layout, nullptr) << name;
    EXPECT_NE(layout->decode, nullptr);
  }
  EXPECT_EQ(FindLayout("nanodet")->default_dfl_bins, 8);
  EXPECT_EQ(FindLayout("yolov8")->default_dfl_bins, 16);
  EXPECT_EQ(FindLayout("yolo-fastestv2")->default_anchors.size(), 2U);
  EXPECT_EQ(FindLayout("no-such-layout"), nullptr);
}

}  // namespace
}  // namespace semnav::perception
