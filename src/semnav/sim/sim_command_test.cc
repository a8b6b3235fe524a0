// `semnav sim` end to end through the built CLI: the light-mode flags and bad input.

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

#include "semnav/core/atomic_file.h"
#include "semnav/core/testing/shared_data.h"
#include "semnav/sim/dataset.h"
#include "semnav/sim/world_io.h"

namespace semnav::sim {
namespace {

namespace fs = std::filesystem;
using testing::CliPath;
using testing::RunCommand;

std::string Quote(const fs::path& p) { return "'" + p.string() + "'"; }

std::string Sim(const std::string& rest) { return Quote(CliPath()) + " sim " + rest; }

TEST(SimCommandTest, LightFlagsLeaveOutColourAndDepthWithoutDetections) {
  testing::TemporaryDirectory dir;
  const fs::path out = dir.path() / "light";
  const auto r = RunCommand(Sim("--out " + Quote(out) + " --duration 8 --no-mono --no-rgb --depth-only-with-detections"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("sim: wrote"), std::string::npos) << r.output;
  const Dataset dataset = LoadDataset(out).ValueOrThrow();
  ASSERT_NE(dataset.camera("rgbd"), nullptr);
  EXPECT_EQ(dataset.camera("mono"), nullptr);
  const DatasetCamera& rgbd = *dataset.camera("rgbd");
  ASSERT_FALSE(rgbd.frames.empty());
  for (const DatasetFrame& frame : rgbd.frames) {
    EXPECT_TRUE(frame.rgb.empty());
    EXPECT_EQ(frame.depth.empty(), LoadDetections(frame.detections).ValueOrThrow().empty());
  }
  EXPECT_FALSE(fs::exists(out / "rgbd" / "rgb"));
}

TEST(SimCommandTest, BrokenWorldFileGivesOneLineNamingFileLineAndFieldAndWritesNothing) {
  testing::TemporaryDirectory dir;
  std::string yaml(BuiltinWorldYaml());
  const std::string official = "{class: couch,";
  const std::size_t at = yaml.find(official);
  ASSERT_NE(at, std::string::npos);
  yaml.replace(at, official.size(), "{class: sofa,");  // a synonym, not an official COCO name
  const std::size_t line = static_cast<std::size_t>(std::count(yaml.begin(), yaml.begin() + static_cast<long>(at), '\n')) + 1;
  ASSERT_TRUE(WriteFileAtomically(dir.path() / "world.yaml", yaml).ok());
  const auto r = RunCommand(Sim(Quote(dir.path() / "world.yaml") + " --out " + Quote(dir.path() / "out")));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_NE(r.output.find("world.yaml:" + std::to_string(line) + ":"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(".class: 'sofa'"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir.path() / "out"));
}

TEST(SimCommandTest, MissingRouteFileIsAnErrorAndWritesNothing) {
  testing::TemporaryDirectory dir;
  const auto r = RunCommand(Sim("--out " + Quote(dir.path() / "out") + " --route " + Quote(dir.path() / "none.yaml")));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("none.yaml"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir.path() / "out"));
}

}  // namespace
}  // namespace semnav::sim
