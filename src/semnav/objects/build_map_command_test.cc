// End to end: `semnav build-map` and `semnav eval-map` on a short simulator run (ground-truth and
// SLAM poses), and their answers to bad input: one line `semnav: ...`, exit code 2, nothing written.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "semnav/core/testing/shared_data.h"
#include "semnav/objects/objects_json.h"

namespace semnav::objects {
namespace {

namespace fs = std::filesystem;
using ::semnav::testing::CliPath;
using ::semnav::testing::RunCommand;

class BuildMapCommand : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new ::semnav::testing::TemporaryDirectory();
    // 40 simulated seconds of the built-in office (the first corridor stretch and room); 20 under
    // the sanitizers (ASan is 10-20x slower). A light run (no colour, depth only on frames with
    // detections), as the demo writes.
#ifdef SEMNAV_SANITIZED
    const char* duration = "20";
#else
    const char* duration = "40";
#endif
    const auto run = RunCommand(CliPath().string() + " sim --out " + dataset().string() + " --seed 4 --duration " +
                                duration + " --no-mono --light 2>&1");
    ASSERT_EQ(run.exit_code, 0) << run.output;
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  static fs::path dataset() { return dir_->path() / "run"; }
  static fs::path Out(const std::string& name) { return dir_->path() / name; }
  static ::semnav::testing::CommandResult BuildMap(const std::string& args) {
    return RunCommand(CliPath().string() + " build-map " + args + " 2>&1");
  }
  static ::semnav::testing::TemporaryDirectory* dir_;
};

::semnav::testing::TemporaryDirectory* BuildMapCommand::dir_ = nullptr;

TEST_F(BuildMapCommand, GroundTruthPosesGiveABundleThatEvalMapScores) {
  const fs::path out = Out("bundle_gt");
  const auto run = BuildMap(dataset().string() + " --out " + out.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  for (const char* file : {"map.yaml", "map.pgm", "objects.json", "semantic_map.png"}) {
    EXPECT_TRUE(fs::exists(out / file)) << file;
  }
  const auto mapped = ReadObjectsJson(out / "objects.json");
  ASSERT_TRUE(mapped.ok()) << mapped.error().ToString();
  EXPECT_FALSE(mapped->objects.empty()) << run.output;
  // Frames of the light run without depth had no detections: skipped and counted, not an error.
  EXPECT_NE(run.output.find("skipped "), std::string::npos) << run.output;
  const auto eval = RunCommand(CliPath().string() + " eval-map " + out.string() + " " +
                               (dataset() / "ground_truth" / "objects.json").string() + " 2>&1");
  ASSERT_EQ(eval.exit_code, 0) << eval.output;
  EXPECT_NE(eval.output.find("Precision"), std::string::npos) << eval.output;
}

// "build-map: F frames, ..." plus "skipped S frames": every camera frame read (all have a pose).
// (No std::regex: GCC 12 warns about its internals under -O1 with the sanitizers.)
int FramesRead(const std::string& output) {
  std::istringstream lines(output);
  int fed = -1, skipped = 0;
  for (std::string line; std::getline(lines, line);) {
    std::istringstream words(line);
    std::string tag, word;
    int n = 0;
    if (!(words >> tag >> word) || tag != "build-map:") continue;
    if (word == "skipped" && (words >> n)) skipped = n;
    if (std::istringstream(word) >> n && (words >> word) && word == "frames,") fed = n;
  }
  return fed < 0 ? -1 : fed + skipped;
}

TEST_F(BuildMapCommand, EveryNthFrameReadsThatShareOfTheFramesAndZeroIsAUsageError) {
  const auto all = BuildMap(dataset().string() + " --out " + Out("bundle_all").string());
  const auto half = BuildMap(dataset().string() + " --every 2 --out " + Out("bundle_half").string());
  ASSERT_EQ(all.exit_code, 0) << all.output;
  ASSERT_EQ(half.exit_code, 0) << half.output;
  const int frames = FramesRead(all.output);
  EXPECT_GT(frames, 10) << all.output;
  EXPECT_EQ(FramesRead(half.output), (frames + 1) / 2) << half.output;
  const auto zero = BuildMap(dataset().string() + " --every 0 --out " + Out("bundle_zero").string());
  EXPECT_EQ(zero.exit_code, 1) << zero.output;
  EXPECT_FALSE(fs::exists(Out("bundle_zero")));
}

TEST_F(BuildMapCommand, SlamPosesMapTheSameObjects) {
  const fs::path gt = Out("bundle_gt2");
  const fs::path slam = Out("bundle_slam");
  ASSERT_EQ(BuildMap(dataset().string() + " --out " + gt.string()).exit_code, 0);
  const auto run = BuildMap(dataset().string() + " --out " + slam.string() + " --poses slam");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("slam"), std::string::npos) << run.output;
  // SLAM starts at the first odometry pose = the true start, so its map frame is the world's: the
  // ground-truth bundle's objects score well against the SLAM bundle (a short drive, small drift).
  const auto eval = RunCommand(CliPath().string() + " eval-map " + slam.string() + " " +
                               (gt / "objects.json").string() + " 2>&1");
  ASSERT_EQ(eval.exit_code, 0) << eval.output;
  const auto a = ReadObjectsJson(gt / "objects.json");
  const auto b = ReadObjectsJson(slam / "objects.json");
  ASSERT_TRUE(a.ok() && b.ok());
  ASSERT_FALSE(a->objects.empty());
  int near = 0;
  for (const auto& o : a->objects) {
    for (const auto& p : b->objects) {
      if (p.class_name == o.class_name && (p.position - o.position).head<2>().norm() < 0.3) {
        ++near;
        break;
      }
    }
  }
  EXPECT_GE(near, static_cast<int>(0.8 * a->objects.size())) << eval.output;
}

// Exactly one line, exit code 2, no bundle folder.
void ExpectBadInput(const ::semnav::testing::CommandResult& run, const std::string& line, const fs::path& out) {
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_EQ(run.output, line + "\n");
  EXPECT_FALSE(fs::exists(out)) << out;
}

TEST_F(BuildMapCommand, BadInputIsOneLineExitTwoAndWritesNothing) {
  const fs::path out = Out("never");
  ExpectBadInput(BuildMap(dataset().string() + " --out " + out.string() + " --projection sonar"),
                 "semnav: --projection: unknown projection 'sonar' (known: rgbd, rgbd-cloud, mono)", out);
  ExpectBadInput(BuildMap(dataset().string() + " --out " + out.string() + " --fusion kalman"),
                 "semnav: fusion: unknown fusion backend 'kalman' (known: naive, semnav)", out);
  const fs::path missing = Out("no_such_run");
  ExpectBadInput(BuildMap(missing.string() + " --out " + out.string()), "semnav: " + missing.string() + ": not a folder",
                 out);
  const fs::path no_file = Out("no_such_poses.txt");
  ExpectBadInput(BuildMap(dataset().string() + " --out " + out.string() + " --poses " + no_file.string()),
                 "semnav: " + no_file.string() + ": --poses: not ground-truth, slam or a trajectory file", out);
  const fs::path bad = Out("bad_poses.txt");
  std::ofstream(bad) << "# TUM trajectory\n1700000000.0 1 2 three 0 0 0 1\n";
  const auto run = BuildMap(dataset().string() + " --out " + out.string() + " --poses " + bad.string());
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_EQ(run.output.rfind("semnav: " + bad.string() + ":2: ", 0), 0u) << run.output;
  EXPECT_EQ(std::count(run.output.begin(), run.output.end(), '\n'), 1) << run.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(BuildMapCommand, EvalMapBadInputIsOneLineExitTwo) {
  const fs::path missing = Out("no_truth.json");
  const auto run = RunCommand(CliPath().string() + " eval-map " + Out("no_bundle").string() + " " + missing.string() +
                              " 2>&1");
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_EQ(std::count(run.output.begin(), run.output.end(), '\n'), 1) << run.output;
  EXPECT_EQ(run.output.rfind("semnav: ", 0), 0u) << run.output;
}

}  // namespace
}  // namespace semnav::objects
