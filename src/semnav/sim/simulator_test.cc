#include "semnav/sim/simulator.h"

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>

#include "semnav/core/atomic_file.h"
#include "semnav/core/testing/shared_data.h"
#include "semnav/sim/dataset.h"
#include "semnav/sim/world_io.h"

namespace semnav::sim {
namespace {

namespace fs = std::filesystem;

// Relative path -> content of every file below `root`.
std::map<std::string, std::string> ReadTree(const fs::path& root) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    if (entry.is_regular_file()) files[fs::relative(entry.path(), root).string()] = ReadFile(entry.path()).value();
  }
  return files;
}

SimulatorOptions ShortRun(std::uint64_t seed) {
  SimulatorOptions options;
  options.seed = seed;
  // Into room 801 and back out: a turn-in-place, a few metres of driving, 12 s.
  options.route = Route{{{1.0, 6.0}, {3.0, 6.0}, {3.0, 3.0}}, 0.0};
  options.duration = 12.0;
  return options;
}

TEST(SimulatorTest, SameSeedGivesByteIdenticalOutput) {
  const World world = LoadBuiltinWorld().ValueOrThrow();
  const std::string yaml(BuiltinWorldYaml());
  testing::TemporaryDirectory tmp;
  ASSERT_TRUE(Simulate(world, yaml, ShortRun(7), tmp.path() / "a").ok());
  ASSERT_TRUE(Simulate(world, yaml, ShortRun(7), tmp.path() / "b").ok());
  ASSERT_TRUE(Simulate(world, yaml, ShortRun(8), tmp.path() / "c").ok());
  const auto a = ReadTree(tmp.path() / "a");
  const auto b = ReadTree(tmp.path() / "b");
  const auto c = ReadTree(tmp.path() / "c");
  ASSERT_GT(a.size(), 40u);  // images, detections, logs, ground truth
  EXPECT_TRUE(a == b);
  EXPECT_NE(a.at("log.clf"), c.at("log.clf"));
  for (const char* file : {"log.clf", "dataset.json", "rgbd/rgb.txt", "rgbd/depth.txt", "rgbd/associations.txt",
                           "rgbd/groundtruth.txt", "rgbd/camera_info.yaml", "mono/rgb.txt", "ground_truth/objects.json",
                           "ground_truth/trajectory.txt", "ground_truth/map.yaml", "ground_truth/map.pgm", "world.yaml"}) {
    EXPECT_TRUE(a.count(file)) << file;
  }
  // No staging folders left behind.
  for (const auto& entry : fs::directory_iterator(tmp.path())) {
    EXPECT_EQ(entry.path().filename().string().find(".partial"), std::string::npos);
  }
}

TEST(SimulatorTest, OdometryWithoutErrorsFollowsTheTruth) {
  const World world = LoadBuiltinWorld().ValueOrThrow();
  SimulatorOptions options = ShortRun(3);
  options.encoders = {0.0, 0.0, 0.0, 0.0, 0.0};
  options.write_images = false;
  options.mono = false;
  testing::TemporaryDirectory tmp;
  Result<SimulationSummary> s = Simulate(world, "", options, tmp.path() / "out");
  ASSERT_TRUE(s.ok()) << s.error().ToString();
  EXPECT_GT(s->distance_m, 3.0);
  // Only encoder quantisation is left (about 4.6 um per pulse here): millimetres after metres.
  EXPECT_LT(s->final_odometry_error_m, 0.01);
  options.encoders = EncoderErrorOptions{};  // the defaults drift measurably
  Result<SimulationSummary> drifting = Simulate(world, "", options, tmp.path() / "out2");
  ASSERT_TRUE(drifting.ok());
  EXPECT_GT(drifting->final_odometry_error_m, s->final_odometry_error_m);
}

TEST(SimulatorTest, LightRunWritesDepthOnlyWhereThereAreDetections) {
  const World world = LoadBuiltinWorld().ValueOrThrow();
  testing::TemporaryDirectory tmp;
  SimulatorOptions full = ShortRun(5);
  full.mono = false;
  SimulatorOptions light = full;
  light.write_rgb = false;
  light.depth_only_with_detections = true;
  ASSERT_TRUE(Simulate(world, "", full, tmp.path() / "full").ok());
  ASSERT_TRUE(Simulate(world, "", light, tmp.path() / "light").ok());
  const Dataset a = LoadDataset(tmp.path() / "full").ValueOrThrow();
  const Dataset b = LoadDataset(tmp.path() / "light").ValueOrThrow();
  const DatasetCamera& ca = *a.camera("rgbd");
  const DatasetCamera& cb = *b.camera("rgbd");
  ASSERT_EQ(ca.frames.size(), cb.frames.size());
  EXPECT_TRUE(cb.has_depth);
  int with_depth = 0, without_depth = 0;
  for (std::size_t i = 0; i < cb.frames.size(); ++i) {
    EXPECT_TRUE(cb.frames[i].rgb.empty());
    // The same detections (the detector never reads the depth noise or the colours).
    EXPECT_EQ(ReadFile(ca.frames[i].detections).value(), ReadFile(cb.frames[i].detections).value());
    const bool detections = !LoadDetections(cb.frames[i].detections).ValueOrThrow().empty();
    EXPECT_EQ(!cb.frames[i].depth.empty(), detections) << "frame " << i;
    (detections ? with_depth : without_depth)++;
    if (detections) {
      EXPECT_TRUE(fs::exists(cb.frames[i].depth));
    }
  }
  EXPECT_GT(with_depth, 0);
  EXPECT_GT(without_depth, 0);  // the option must have left some depth out
  EXPECT_FALSE(fs::exists(tmp.path() / "light" / "rgbd" / "rgb"));
  EXPECT_EQ(ReadFile(tmp.path() / "full" / "log.clf").value(), ReadFile(tmp.path() / "light" / "log.clf").value());
}

TEST(SimulatorTest, RefusesToReplaceAForeignFolder) {
  const World world = LoadBuiltinWorld().ValueOrThrow();
  testing::TemporaryDirectory tmp;
  ASSERT_TRUE(WriteFileAtomically(tmp.path() / "mine" / "notes.txt", "keep me").ok());
  SimulatorOptions options = ShortRun(1);
  options.duration = 1.0;
  EXPECT_FALSE(Simulate(world, "", options, tmp.path() / "mine").ok());
  EXPECT_TRUE(fs::exists(tmp.path() / "mine" / "notes.txt"));
}

}  // namespace
}  // namespace semnav::sim
