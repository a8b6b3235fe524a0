#include "semnav/io/map_server.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "semnav/core/angle.h"
#include "semnav/core/atomic_file.h"
#include "semnav/core/testing/shared_data.h"

namespace semnav::io {
namespace {

using semnav::testing::TemporaryDirectory;

void WriteBytes(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

msg::OccupancyGrid SampleGrid() {
  msg::OccupancyGrid grid;
  grid.info.width = 7;
  grid.info.height = 5;
  grid.info.resolution = 0.05f;
  grid.info.origin = Pose3::FromXyzRpy(-1.5, 2.25, 0.0, 0.0, 0.0, 0.3);
  const std::int8_t values[] = {-1, 0, 100, 25, 26, 64, 65, 99, 10};
  for (std::size_t i = 0; i < 35; ++i) grid.data.push_back(values[i % 9]);
  return grid;
}

TEST(MapServer, RoundTripIsByteStable) {
  TemporaryDirectory dir;
  const msg::OccupancyGrid grid = SampleGrid();
  ASSERT_TRUE(WriteMapServerMap(dir.path() / "a/map.yaml", grid).ok());
  const std::string yaml_a = ReadFile(dir.path() / "a/map.yaml").value();
  const std::string pgm_a = ReadFile(dir.path() / "a/map.pgm").value();
  EXPECT_EQ(yaml_a,
            "image: map.pgm\nresolution: 0.050000\norigin: [-1.500000, 2.250000, 0.300000]\nnegate: 0\n"
            "occupied_thresh: 0.65\nfree_thresh: 0.196\n\n");
  EXPECT_EQ(pgm_a.substr(0, 2), "P5");

  const auto loaded = ReadMapServerMap(dir.path() / "a/map.yaml");
  ASSERT_TRUE(loaded.ok()) << loaded.error().ToString();
  ASSERT_EQ(loaded->grid.info.width, 7u);
  ASSERT_EQ(loaded->grid.info.height, 5u);
  // map_saver: [0, 25] -> free, [65, 100] -> occupied, the rest unknown; loaded back trinary.
  for (std::size_t i = 0; i < grid.data.size(); ++i) {
    const int v = grid.data[i];
    const int expected = (v >= 0 && v <= 25) ? 0 : (v >= 65 ? 100 : -1);
    EXPECT_EQ(loaded->grid.data[i], expected) << "cell " << i << " value " << v;
  }
  EXPECT_NEAR(loaded->grid.info.origin.yaw(), 0.3, 1e-9);
  ASSERT_TRUE(WriteMapServerMap(dir.path() / "b/map.yaml", loaded->grid).ok());
  EXPECT_EQ(ReadFile(dir.path() / "b/map.yaml").value(), yaml_a);
  EXPECT_EQ(ReadFile(dir.path() / "b/map.pgm").value(), pgm_a);
}

TEST(MapServer, LoadsAHandWrittenNegatedMapWithOriginYaw) {
  TemporaryDirectory dir;
  // 3 x 2 image; with negate black (0) is free and white (255) occupied.
  std::filesystem::create_directories(dir.path() / "maps");
  WriteBytes(dir.path() / "maps/room.pgm", std::string("P5\n# hand made\n3 2\n255\n") +
                                               std::string{'\x00', '\xff', '\x80', '\xff', '\x00', '\x30'});
  WriteBytes(dir.path() / "maps/room.yaml",
             "image: room.pgm\nresolution: 0.1\norigin: [1.0, -2.0, 1.5707963267948966]\nnegate: 1\n"
             "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
  const auto map = ReadMapServerMap(dir.path() / "maps/room.yaml");
  ASSERT_TRUE(map.ok()) << map.error().ToString();
  const msg::OccupancyGrid& g = map->grid;
  ASSERT_EQ(g.info.width, 3u);
  ASSERT_EQ(g.info.height, 2u);
  EXPECT_FLOAT_EQ(g.info.resolution, 0.1f);
  EXPECT_TRUE(map->metadata.negate);
  EXPECT_EQ(map->metadata.image, dir.path() / "maps/room.pgm");  // relative to the YAML's folder
  // Image row 0 (top) is grid row 1 (max y).
  EXPECT_EQ(g.at(0, 1), 0);     // 0   -> negated 255 -> p = 0      -> free
  EXPECT_EQ(g.at(1, 1), 100);   // 255 -> negated 0   -> p = 1      -> occupied
  EXPECT_EQ(g.at(2, 1), -1);    // 128 -> negated 127 -> p = 0.502  -> unknown
  EXPECT_EQ(g.at(0, 0), 100);
  EXPECT_EQ(g.at(1, 0), 0);
  EXPECT_EQ(g.at(2, 0), 0);     // 48  -> negated 207 -> p = 0.188  -> free (< 0.196)
  EXPECT_NEAR(g.info.origin.translation().x(), 1.0, 1e-12);
  EXPECT_NEAR(g.info.origin.translation().y(), -2.0, 1e-12);
  EXPECT_NEAR(g.info.origin.yaw(), kPi / 2, 1e-12);
}

TEST(MapServer, ScaleAndRawModes) {
  TemporaryDirectory dir;
  // BGRA PNG: grey 100 opaque, grey 100 transparent, grey 42 opaque.
  cv::Mat image(1, 3, CV_8UC4);
  image.at<cv::Vec4b>(0, 0) = {100, 100, 100, 255};
  image.at<cv::Vec4b>(0, 1) = {100, 100, 100, 0};
  image.at<cv::Vec4b>(0, 2) = {42, 42, 42, 255};
  ASSERT_TRUE(cv::imwrite((dir.path() / "m.png").string(), image));
  const std::string common =
      "image: m.png\nresolution: 0.05\norigin: [0, 0, 0]\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
  WriteBytes(dir.path() / "scale.yaml", common + "negate: 0\nmode: scale\n");
  const auto scale = ReadMapServerMap(dir.path() / "scale.yaml");
  ASSERT_TRUE(scale.ok()) << scale.error().ToString();
  // p = 155/255 = 0.6078; ratio = (0.6078 - 0.196) / 0.454 = 0.9071; 99 * ratio = 89.8 -> 89.
  EXPECT_EQ(scale->grid.data[0], 89);
  EXPECT_EQ(scale->grid.data[1], -1);   // transparent -> unknown
  EXPECT_EQ(scale->grid.data[2], 100);  // p = 213/255 = 0.835 > 0.65
  WriteBytes(dir.path() / "raw.yaml", common + "negate: 1\nmode: raw\n");
  const auto raw = ReadMapServerMap(dir.path() / "raw.yaml");
  ASSERT_TRUE(raw.ok()) << raw.error().ToString();
  EXPECT_EQ(raw->grid.data[2], static_cast<std::int8_t>(213));  // 255 - 42, wrapped into int8 as map_server does
}

struct BadMap {
  const char* name;
  std::string yaml;
  std::string pgm;                 // written as map.pgm unless empty
  std::string error_after_dir;     // expected error with "<dir>/" stripped
};

class MapServerBadInput : public ::testing::TestWithParam<BadMap> {};

const std::string kGoodPgm = std::string("P5\n3 2\n255\n") + std::string(6, '\xfe');
const std::string kYamlTail = "origin: [0.0, 0.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";

TEST_P(MapServerBadInput, GivesTheLineNumberedError) {
  TemporaryDirectory dir;
  WriteBytes(dir.path() / "map.yaml", GetParam().yaml);
  if (!GetParam().pgm.empty()) WriteBytes(dir.path() / "map.pgm", GetParam().pgm);
  const auto map = ReadMapServerMap(dir.path() / "map.yaml");
  ASSERT_FALSE(map.ok());
  std::string expected = dir.path().string() + "/" + GetParam().error_after_dir;
  if (const auto at = expected.find("DIR"); at != std::string::npos) expected.replace(at, 3, dir.path().string());
  EXPECT_EQ(map.error().ToString(), expected);
}

INSTANTIATE_TEST_SUITE_P(
    AllCases, MapServerBadInput,
    ::testing::Values(
        BadMap{"MissingImage", "image: nothere.pgm\nresolution: 0.05\n" + kYamlTail, "",
               "map.yaml:1: image: map image '" + std::string("DIR") + "/nothere.pgm' not found"},
        BadMap{"PgmWrongMagic", "image: map.pgm\nresolution: 0.05\n" + kYamlTail, "P2\n3 2\n255\n1 2 3 4 5 6\n",
               "map.pgm:1: not a binary PGM: magic number 'P2', expected 'P5'"},
        BadMap{"PgmBadWidth", "image: map.pgm\nresolution: 0.05\n" + kYamlTail, "P5\n# c\nx 2\n255\n",
               "map.pgm:3: width: 'x' is not a number"},
        BadMap{"PgmTruncated", "image: map.pgm\nresolution: 0.05\n" + kYamlTail, "P5\n3 2\n255\n\xfe\xfe\xfe\xfe",
               "map.pgm:4: truncated pixel data: 4 of 6 bytes (3 x 2)"},
        BadMap{"PgmTooLong", "image: map.pgm\nresolution: 0.05\n" + kYamlTail, kGoodPgm + "\xfe",
               "map.pgm:4: pixel data has 7 bytes, 3 x 2 needs 6"},
        BadMap{"MissingResolution", "image: map.pgm\n" + kYamlTail, kGoodPgm,
               "map.yaml:1: resolution: missing (map_server requires it)"},
        BadMap{"MissingOrigin",
               "image: map.pgm\nresolution: 0.05\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.1\n", kGoodPgm,
               "map.yaml:1: origin: missing (map_server requires it)"},
        BadMap{"NegativeResolution", "image: map.pgm\nresolution: -0.05\n" + kYamlTail, kGoodPgm,
               "map.yaml:2: resolution: must be > 0 (got -0.05)"},
        BadMap{"NonNumericResolution", "image: map.pgm\nresolution: fine\n" + kYamlTail, kGoodPgm,
               "map.yaml:2: resolution: 'fine' is not a finite number"},
        BadMap{"UnknownMode", "image: map.pgm\nresolution: 0.05\n" + kYamlTail + "mode: fancy\n", kGoodPgm,
               "map.yaml:7: mode: unknown mode 'fancy' (trinary, scale or raw)"},
        BadMap{"UnknownKey", "image: map.pgm\nresolution: 0.05\nresolutoin: 0.1\n" + kYamlTail, kGoodPgm,
               "map.yaml:3: resolutoin: unknown key"},
        BadMap{"BadOrigin",
               "image: map.pgm\nresolution: 0.05\norigin: [1, 2]\nnegate: 0\noccupied_thresh: 0.6\nfree_thresh: 0.1\n",
               kGoodPgm, "map.yaml:3: origin: must be [x, y, yaw]"},
        BadMap{
            "ThresholdsSwapped",
            "image: map.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.2\nfree_thresh: 0.6\n",
            kGoodPgm, "map.yaml:6: free_thresh: 0.6 is above occupied_thresh 0.2"},
        BadMap{"YamlSyntax", "image: map.pgm\nresolution: [0.05\n", kGoodPgm,
               "map.yaml:3: YAML syntax error: end of sequence flow not found"}),
    [](const ::testing::TestParamInfo<BadMap>& info) { return info.param.name; });

}  // namespace
}  // namespace semnav::io
