#include "semnav/objects/semantic_map_bundle.h"

#include <gtest/gtest.h>

#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "semnav/core/testing/shared_data.h"
#include "semnav/objects/class_style.h"

namespace semnav::objects {
namespace {

SemanticMapBundle SmallBundle() {
  SemanticMapBundle bundle;
  msg::OccupancyGrid& grid = bundle.grid;
  grid.info.resolution = 0.05f;
  grid.info.width = 80;
  grid.info.height = 60;
  grid.info.origin = Pose3::FromPose2(Pose2(-1.0, -0.5, 0.0));
  grid.data.assign(80 * 60, msg::OccupancyGrid::kUnknown);
  for (std::uint32_t y = 5; y < 55; ++y) {
    for (std::uint32_t x = 5; x < 75; ++x) grid.at(x, y) = (x == 5 || x == 74 || y == 5 || y == 54) ? 100 : 0;
  }
  bundle.objects.objects.push_back({"chair_0", "chair", {0.5, 1.0, 0.45}, {0.5, 0.5, 0.9}, 0.4, 0.9, 7});
  bundle.objects.objects.push_back({"tv_1", "tv", {1.8, 1.5, 0.6}, {0.6, 0.15, 0.4}, 0.0, 0.8, 3});
  return bundle;
}

TEST(SemanticMapBundle, RoundTripKeepsGridAndObjects) {
  testing::TemporaryDirectory dir;
  const SemanticMapBundle bundle = SmallBundle();
  ASSERT_TRUE(WriteSemanticMapBundle(dir.path() / "bundle", bundle).ok());
  for (const char* file : {"map.yaml", "map.pgm", "objects.json", "semantic_map.png"}) {
    EXPECT_TRUE(std::filesystem::exists(dir.path() / "bundle" / file)) << file;
  }
  const auto read = ReadSemanticMapBundle(dir.path() / "bundle");
  ASSERT_TRUE(read.ok()) << read.error().ToString();
  EXPECT_EQ(read->grid.info.width, bundle.grid.info.width);
  EXPECT_EQ(read->grid.info.height, bundle.grid.info.height);
  EXPECT_NEAR(read->grid.info.origin.translation().x(), -1.0, 1e-6);
  EXPECT_EQ(read->grid.data, bundle.grid.data);
  ASSERT_EQ(read->objects.objects.size(), 2u);
  EXPECT_EQ(read->objects.objects[1].class_name, "tv");
  EXPECT_EQ(read->objects.objects[0].position, bundle.objects.objects[0].position);
  // Writing again replaces the bundle; no staging folder is left behind.
  ASSERT_TRUE(WriteSemanticMapBundle(dir.path() / "bundle", bundle).ok());
  int entries = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir.path())) ++entries;
  EXPECT_EQ(entries, 1);
}

TEST(SemanticMapBundle, RefusesToReplaceSomethingElse) {
  testing::TemporaryDirectory dir;
  std::filesystem::create_directories(dir.path() / "photos");
  std::ofstream(dir.path() / "photos" / "cat.jpg") << "x";
  EXPECT_FALSE(WriteSemanticMapBundle(dir.path() / "photos", SmallBundle()).ok());
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "photos" / "cat.jpg"));
}

TEST(SemanticMapRender, ObjectsAreFilledInTheirClassColour) {
  const SemanticMapBundle bundle = SmallBundle();
  const cv::Mat image = RenderSemanticMap(bundle.grid, bundle.objects.objects);
  ASSERT_FALSE(image.empty());
  // The crop keeps the whole known area (all of the walls), scaled by an integer factor, plus a legend.
  const int scale = 1000 / 80;
  EXPECT_GE(image.cols, 80 * scale);
  // The chair's centre pixel: world (0.5, 1.0) -> grid cell (30, 30), image row from the top.
  const cv::Vec3b chair = image.at<cv::Vec3b>((60 - 30) * scale - scale / 2, 30 * scale + scale / 2);
  const cv::Scalar expected = ClassColor("chair");
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(chair[c], expected[c], 1);
  // A wall cell is black, a free cell white.
  EXPECT_EQ(image.at<cv::Vec3b>((60 - 5) * scale - 1, 5 * scale + 1), cv::Vec3b(0, 0, 0));
  EXPECT_EQ(image.at<cv::Vec3b>((60 - 20) * scale, 60 * scale), cv::Vec3b(255, 255, 255));
}

}  // namespace
}  // namespace semnav::objects
