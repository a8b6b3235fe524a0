#include "semnav/slam/slam_config_io.h"

#include <gtest/gtest.h>

#include <fstream>

#include "semnav/core/testing/shared_data.h"

namespace semnav::slam {
namespace {

TEST(SlamConfig, ReadsKnownKeys) {
  testing::TemporaryDirectory dir;
  const auto path = dir.path() / "slam.yaml";
  std::ofstream(path) << "mode: rbpf\nlaser_forward_offset: 0.25\ngraph:\n  node_min_distance: 0.3\nrbpf:\n  particles: 12\n"
                          "  alpha1: 0.2\n";
  auto config = ReadSlamConfig(path);
  ASSERT_TRUE(config.ok()) << config.error().ToString();
  EXPECT_EQ(config->mode, SlamMode::kRbpf);
  EXPECT_DOUBLE_EQ(config->graph.node_min_distance, 0.3);
  EXPECT_EQ(config->rbpf.particles, 12);
  EXPECT_DOUBLE_EQ(config->rbpf.motion.alpha1, 0.2);
  EXPECT_EQ(config->laser_forward_offset, 0.25);
}

TEST(SlamConfig, UnknownKeyIsFatalAndNamed) {
  testing::TemporaryDirectory dir;
  const auto path = dir.path() / "slam.yaml";
  std::ofstream(path) << "graph:\n  node_min_distance: 0.3\n  loop_min_scroe: 0.5\n";
  auto config = ReadSlamConfig(path);
  ASSERT_FALSE(config.ok());
  EXPECT_EQ(config.error().field, "graph.loop_min_scroe");
  EXPECT_EQ(config.error().line, 3);
  EXPECT_NE(config.error().ToString().find("slam.yaml:3"), std::string::npos) << config.error().ToString();
  std::ofstream(path) << "grahp:\n  x: 1\n";
  auto top = ReadSlamConfig(path);
  ASSERT_FALSE(top.ok());
  EXPECT_EQ(top.error().field, "grahp");
}

TEST(SlamConfig, InvalidValueIsNamed) {
  testing::TemporaryDirectory dir;
  const auto path = dir.path() / "slam.yaml";
  std::ofstream(path) << "rbpf:\n  particles: 0\n";
  auto config = ReadSlamConfig(path);
  ASSERT_FALSE(config.ok());
  EXPECT_EQ(config.error().field, "particles");
  std::ofstream(path) << "graph:\n  resolution: abc\n";
  auto typed = ReadSlamConfig(path);
  ASSERT_FALSE(typed.ok());
  EXPECT_EQ(typed.error().field, "graph.resolution");
  for (const char* offset : {"abc", ".nan"}) {
    std::ofstream(path) << "laser_forward_offset: " << offset << "\n";
    auto bad_offset = ReadSlamConfig(path);
    ASSERT_FALSE(bad_offset.ok()) << offset;
    EXPECT_EQ(bad_offset.error().field, "laser_forward_offset") << offset;
  }
}

}  // namespace
}  // namespace semnav::slam
