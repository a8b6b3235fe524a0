#include "semnav/perception/internal/area_resize.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

namespace semnav::perception::internal {
namespace {

// Same filter as OpenCV's INTER_AREA: at most 1 grey level apart (float summation order), rarely.
void ExpectSameAsOpenCv(const cv::Mat& image, cv::Size size) {
  cv::Mat ours, theirs;
  ResizeArea(image, ours, size);
  cv::resize(image, theirs, size, 0.0, 0.0, cv::INTER_AREA);
  ASSERT_EQ(ours.size(), theirs.size());
  ASSERT_EQ(ours.type(), theirs.type());
  cv::Mat diff;
  cv::absdiff(ours, theirs, diff);
  double max_diff = 0.0;
  cv::minMaxLoc(diff.reshape(1), nullptr, &max_diff);
  EXPECT_LE(max_diff, 1.0) << image.size() << " -> " << size;
  EXPECT_LT(cv::countNonZero(diff.reshape(1)), static_cast<int>(diff.total() * 3 / 100 + 1)) << size;
}

TEST(AreaResizeTest, MatchesOpenCvInterAreaForFractionalRatios) {
  cv::Mat image(426, 640, CV_8UC3);
  cv::RNG rng(7);
  rng.fill(image, cv::RNG::UNIFORM, 0, 256);
  cv::GaussianBlur(image, image, cv::Size(5, 5), 1.5);  // photo-like local structure
  for (cv::Size size : {cv::Size(352, 352), cv::Size(416, 277), cv::Size(320, 213), cv::Size(320, 240),
                        cv::Size(640, 426), cv::Size(213, 142), cv::Size(1, 1)}) {
    ExpectSameAsOpenCv(image, size);
  }
  cv::Mat odd(375, 500, CV_8UC3);
  rng.fill(odd, cv::RNG::UNIFORM, 0, 256);
  ExpectSameAsOpenCv(odd, cv::Size(416, 312));
  ExpectSameAsOpenCv(odd, cv::Size(352, 352));
}

TEST(AreaResizeTest, ConstantImageStaysConstantAndUpscaleFallsBack) {
  const cv::Mat flat(100, 90, CV_8UC3, cv::Scalar(10, 200, 255));
  cv::Mat out;
  ResizeArea(flat, out, cv::Size(37, 23));
  for (int c = 0; c < 3; ++c) {
    cv::Mat channel;
    cv::extractChannel(out, channel, c);
    EXPECT_EQ(cv::countNonZero(channel != flat.at<cv::Vec3b>(0, 0)[c]), 0) << c;
  }
  ExpectSameAsOpenCv(flat, cv::Size(120, 60));  // wider: OpenCV's own path
}

}  // namespace
}  // namespace semnav::perception::internal
