#include "semnav/io/png.h"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "semnav/core/testing/shared_data.h"

namespace semnav::io {
namespace {

using semnav::testing::TemporaryDirectory;

// A random image of the given type: every pixel value differs, so a channel-order, byte-order or
// row-stride mistake cannot survive the round trip.
cv::Mat RandomImage(int type, int rows, int cols, unsigned seed) {
  cv::Mat image(rows, cols, type);
  cv::RNG rng(seed);
  rng.fill(image, cv::RNG::UNIFORM, 0, CV_MAT_DEPTH(type) == CV_16U ? 65536 : 256);
  return image;
}

bool SameImage(const cv::Mat& a, const cv::Mat& b) {
  return a.type() == b.type() && a.size() == b.size() && cv::norm(a, b, cv::NORM_INF) == 0.0;
}

TEST(Png, EverySupportedTypeRoundTripsExactlyThroughOpenCv) {
  TemporaryDirectory dir;
  for (int type : {CV_8UC1, CV_8UC3, CV_8UC4, CV_16UC1}) {
    for (bool fast : {true, false}) {
      const cv::Mat image = RandomImage(type, 37, 53, static_cast<unsigned>(type + fast));
      const std::filesystem::path path = dir.path() / ("img_" + std::to_string(type) + (fast ? "f" : "a") + ".png");
      PngOptions options;
      options.adaptive_row_filters = !fast;
      ASSERT_TRUE(WritePng(path, image, options).ok()) << type;
      const cv::Mat back = cv::imread(path.string(), cv::IMREAD_UNCHANGED);
      EXPECT_TRUE(SameImage(image, back)) << "type " << type << (fast ? " fast" : " adaptive");
    }
  }
}

TEST(Png, SubMatrixWithRowPaddingIsWrittenRowByRow) {
  TemporaryDirectory dir;
  const cv::Mat big = RandomImage(CV_16UC1, 40, 60, 7);
  const cv::Mat roi = big(cv::Rect(5, 3, 31, 17));  // not continuous: stride != width
  ASSERT_FALSE(roi.isContinuous());
  ASSERT_TRUE(WritePng(dir.path() / "roi.png", roi).ok());
  EXPECT_TRUE(SameImage(roi.clone(), cv::imread((dir.path() / "roi.png").string(), cv::IMREAD_UNCHANGED)));
}

TEST(Png, UnsupportedImagesAreRefusedAndNothingIsWritten) {
  TemporaryDirectory dir;
  const std::filesystem::path path = dir.path() / "bad.png";
  for (const cv::Mat& image : {cv::Mat(), cv::Mat(4, 4, CV_32FC1, cv::Scalar(1.0)), cv::Mat(4, 4, CV_16UC3)}) {
    const Status s = WritePng(path, image);
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.error().file, path.string());
  }
  PngOptions options;
  options.compression_level = 10;
  EXPECT_FALSE(WritePng(path, cv::Mat(4, 4, CV_8UC1), options).ok());
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

TEST(Png, UnwritableFolderGivesAnErrorNamingThePath) {
  TemporaryDirectory dir;
  const std::filesystem::path blocker = dir.path() / "file";
  ASSERT_TRUE(WritePng(blocker, cv::Mat(2, 2, CV_8UC1, cv::Scalar(3))).ok());
  const Status s = WritePng(blocker / "sub" / "x.png", cv::Mat(2, 2, CV_8UC1, cv::Scalar(3)));
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().ToString().find((blocker / "sub").string()), std::string::npos) << s.error().ToString();
}

}  // namespace
}  // namespace semnav::io
