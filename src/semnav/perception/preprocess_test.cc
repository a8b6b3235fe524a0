#include "semnav/perception/preprocess.h"

#include <gtest/gtest.h>

namespace semnav::perception {
namespace {

PreprocessOptions Square(int size, ResizeMode mode) {
  PreprocessOptions o;
  o.width = size;
  o.height = size;
  o.resize = mode;
  return o;
}

TEST(PreprocessTest, PlanResizeKeepsAspectRatioAndCentres) {
  // 640 x 480 into 416: r = 0.65 -> 416 x 312, centred: top = (416 - 312) / 2 = 52.
  const ResizePlan centre = PlanResize(Square(416, ResizeMode::kLetterboxCentre), 640, 480);
  EXPECT_EQ(centre.width, 416);
  EXPECT_EQ(centre.height, 312);
  EXPECT_EQ(centre.left, 0);
  EXPECT_EQ(centre.top, 52);
  // 480 x 640 (portrait), top-left (YOLOX): 312 x 416 at (0, 0).
  const ResizePlan top_left = PlanResize(Square(416, ResizeMode::kLetterboxTopLeft), 480, 640);
  EXPECT_EQ(top_left.width, 312);
  EXPECT_EQ(top_left.height, 416);
  EXPECT_EQ(top_left.left, 0);
  EXPECT_EQ(top_left.top, 0);
  // 500 x 375 at 320: int(375 * 320 / 500) = 240.
  EXPECT_EQ(PlanResize(Square(320, ResizeMode::kLetterboxCentre), 500, 375).height, 240);
  const ResizePlan stretch = PlanResize(Square(320, ResizeMode::kStretch), 640, 480);
  EXPECT_EQ(stretch.width, 320);
  EXPECT_EQ(stretch.height, 320);
}

TEST(PreprocessTest, NormalisesPerChannelSwapsAndPads) {
  PreprocessOptions o = Square(8, ResizeMode::kLetterboxCentre);
  o.swap_rb = true;
  o.scale = 2.0;
  o.mean = {10.0, 20.0, 30.0};
  o.std = {2.0, 4.0, 5.0};
  o.pad_value = 50.0;
  Preprocessor pre(o);
  const cv::Mat image(4, 8, CV_8UC3, cv::Scalar(100, 120, 140));  // B, G, R
  InputTransform t;
  const cv::Mat& blob = pre.Run(image, &t);
  ASSERT_EQ(blob.dims, 4);
  ASSERT_EQ(blob.size[1], 3);
  auto at = [&](int c, int y, int x) { return blob.ptr<float>()[(c * 8 + y) * 8 + x]; };
  // Channel 0 is R after the swap: (140 - 10) * 2 / 2 = 130; G: (120 - 20) * 2 / 4 = 50; B: (100 - 30) * 2 / 5 = 28.
  EXPECT_FLOAT_EQ(at(0, 4, 4), 130.0F);
  EXPECT_FLOAT_EQ(at(1, 4, 4), 50.0F);
  EXPECT_FLOAT_EQ(at(2, 4, 4), 28.0F);
  // 8 x 4 image fits as 8 x 4 at top 2: rows 0-1 and 6-7 are pad, (50 - mean) * scale / std.
  EXPECT_FLOAT_EQ(at(0, 0, 0), 40.0F);
  EXPECT_FLOAT_EQ(at(2, 7, 3), 8.0F);
  EXPECT_DOUBLE_EQ(t.offset_y, 2.0);
  EXPECT_DOUBLE_EQ(t.scale_x, 1.0);
}

TEST(PreprocessTest, InputTransformMapsBoxesBackToTheImage) {
  // A 640 x 480 image letterboxed into 416 (scale 0.65, top 52): an input box maps back exactly.
  InputTransform t{0.65, 0.65, 0.0, 52.0};
  const cv::Rect2f image_box = t.ToImage({65.0F, 117.0F, 130.0F, 65.0F});
  EXPECT_NEAR(image_box.x, 100.0F, 1e-3);
  EXPECT_NEAR(image_box.y, 100.0F, 1e-3);
  EXPECT_NEAR(image_box.width, 200.0F, 1e-3);
  EXPECT_NEAR(image_box.height, 100.0F, 1e-3);
}

TEST(PreprocessTest, GreyImagesAreExpandedToThreeChannels) {
  Preprocessor pre(Square(4, ResizeMode::kStretch));
  const cv::Mat grey(4, 4, CV_8UC1, cv::Scalar(77));
  const cv::Mat& blob = pre.Run(grey, nullptr);
  for (int c = 0; c < 3; ++c) EXPECT_FLOAT_EQ(blob.ptr<float>()[c * 16 + 5], 77.0F);
}

}  // namespace
}  // namespace semnav::perception
