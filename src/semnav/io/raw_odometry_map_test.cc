#include "semnav/io/raw_odometry_map.h"

#include <gtest/gtest.h>

#include <fmt/format.h>

#include <fstream>

#include "semnav/core/angle.h"
#include "semnav/core/atomic_file.h"
#include "semnav/core/testing/shared_data.h"
#include "semnav/io/carmen_writer.h"
#include "semnav/io/map_server.h"

namespace semnav::io {
namespace {

using semnav::testing::CliPath;
using semnav::testing::RunCommand;
using semnav::testing::TemporaryDirectory;

// A robot at (2, 1) in a square room [0, 4] x [0, 2] (walls at x = 0, 4 and y = 0, 2), seen by a
// 361-beam FLASER looking along +x, written to a CARMEN log: the wall cells must come out occupied
// where the analytic ranges end, in the grid and in the saved map.
constexpr int kRoomScans = 5;

std::filesystem::path WriteRoomLog(const std::filesystem::path& path) {
  CarmenWriter writer(path);
  msg::LaserScan scan;
  const std::size_t n = 361;
  scan.angle_min = static_cast<float>(-kPi / 2);
  scan.angle_max = static_cast<float>(kPi / 2);
  scan.angle_increment = static_cast<float>(kPi / (n - 1));
  scan.range_min = 0.01f;
  scan.range_max = 30.0f;
  for (std::size_t i = 0; i < n; ++i) {
    const double a = scan.BeamAngle(i);
    const double c = std::cos(a), s = std::sin(a);
    double r = 1e9;
    if (c > 1e-9) r = std::min(r, 2.0 / c);              // x = 4 wall
    if (s > 1e-9) r = std::min(r, 1.0 / s);              // y = 2 wall
    if (s < -1e-9) r = std::min(r, -1.0 / s);            // y = 0 wall
    scan.ranges.push_back(static_cast<float>(r));
  }
  // Five scans from the same pose: one miss (p = 0.4) is not yet "free" at map_saver's 0.196.
  for (int k = 0; k < kRoomScans; ++k) {
    scan.header.stamp = Time::FromSeconds(1.0 + 0.2 * k);
    EXPECT_TRUE(writer.WriteFlaser(scan, Pose2(2.0, 1.0, 0.0), Pose2(2.0, 1.0, 0.0)).ok());
  }
  EXPECT_TRUE(writer.Close().ok());
  return path;
}

TEST(RawOdometryMap, AnalyticRoomWallsAreOccupied) {
  TemporaryDirectory dir;
  const auto scans = LoadScans(WriteRoomLog(dir.path() / "room.clf"));
  ASSERT_EQ(scans.size(), static_cast<std::size_t>(kRoomScans));
  RawOdometryMapOptions options;
  options.grid.resolution = 0.1;
  const RawOdometryMap map = BuildRawOdometryMap(scans, options);
  const auto& g = map.grid;
  // Wall points just inside the walls (the beam end cells).
  EXPECT_EQ(g.State(g.WorldToCell({3.98, 1.0})), grid::CellState::kOccupied);
  EXPECT_EQ(g.State(g.WorldToCell({3.0, 1.98})), grid::CellState::kOccupied);
  EXPECT_EQ(g.State(g.WorldToCell({2.5, 0.01})), grid::CellState::kOccupied);
  // The interior in front of the robot is free, behind the robot (x < 2, not seen) unknown.
  EXPECT_EQ(g.State(g.WorldToCell({3.0, 1.0})), grid::CellState::kFree);
  EXPECT_EQ(g.State(g.WorldToCell({1.0, 1.0})), grid::CellState::kUnknown);
  ASSERT_EQ(map.trajectory.size(), static_cast<std::size_t>(kRoomScans));
  EXPECT_TRUE(map.trajectory[0].isApprox(Eigen::Vector2d(2.0, 1.0)));
  const cv::Mat preview = MapPreviewImage(g.ToMessage(), map.trajectory);
  EXPECT_GE(std::min(preview.rows, preview.cols), 600);
  EXPECT_EQ(preview.type(), CV_8UC3);
}

TEST(ScanToGridCommand, WritesAMapThatMapInfoReads) {
  TemporaryDirectory dir;
  const auto log = WriteRoomLog(dir.path() / "room.clf");
  const auto yaml = dir.path() / "out/room.yaml";
  const auto run = RunCommand(fmt::format("'{}' scan-to-grid '{}' --out '{}' --resolution 0.1", CliPath().string(),
                                          log.string(), yaml.string()));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("5/5 scans inserted"), std::string::npos) << run.output;  // progress
  for (const char* name : {"room.yaml", "room.pgm", "room.png"}) {
    EXPECT_TRUE(std::filesystem::exists(dir.path() / "out" / name)) << name;
  }
  const auto loaded = ReadMapServerMap(yaml);
  ASSERT_TRUE(loaded.ok()) << loaded.error().ToString();
  EXPECT_FLOAT_EQ(loaded->grid.info.resolution, 0.1f);
  const auto info = RunCommand(fmt::format("'{}' map-info '{}'", CliPath().string(), yaml.string()));
  ASSERT_EQ(info.exit_code, 0) << info.output;
  EXPECT_NE(info.output.find(fmt::format("size: {} x {} cells", loaded->grid.info.width, loaded->grid.info.height)),
            std::string::npos)
      << info.output;
  EXPECT_NE(info.output.find("resolution: 0.100 m/cell"), std::string::npos) << info.output;
}

TEST(ScanToGridCommand, BadLogExitsWithTwoAndWritesNothing) {
  TemporaryDirectory dir;
  const auto log = dir.path() / "bad.clf";
  std::ofstream(log) << "ODOM 0 0 0 0 0 0 1 h 1\nFLASER 3 1.0 x 1.0 0 0 0 0 0 0 1 h 1\n";
  const auto run = RunCommand(fmt::format("'{}' scan-to-grid '{}' --out '{}'", CliPath().string(), log.string(),
                                          (dir.path() / "out/map.yaml").string()));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.output, "semnav: " + log.string() + ":2: FLASER range 2: 'x' is not a number\n");
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "out"));
  const auto usage = RunCommand(fmt::format("'{}' scan-to-grid '{}' --out m.yaml --resolution -1", CliPath().string(),
                                            log.string()));
  EXPECT_EQ(usage.exit_code, 1);
}

TEST(MapInfoCommand, BadMapExitsWithTwo) {
  TemporaryDirectory dir;
  const auto yaml = dir.path() / "map.yaml";
  std::ofstream(yaml) << "image: map.pgm\nresolution: -1\norigin: [0, 0, 0]\nnegate: 0\n"
                         "occupied_thresh: 0.65\nfree_thresh: 0.196\n";
  const auto run = RunCommand(fmt::format("'{}' map-info '{}'", CliPath().string(), yaml.string()));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.output, "semnav: " + yaml.string() + ":2: resolution: must be > 0 (got -1)\n");
}

TEST(ScanToGridCommand, IntelMapShowsTheFloor) {
  SEMNAV_REQUIRE_SHARED_DATA(shared);
#ifdef SEMNAV_SANITIZED
  GTEST_SKIP() << "whole intel log: release build only";
#endif
  const auto scans = LoadScans(shared / "datasets/laser/intel/intel.clf.gz");
  ASSERT_EQ(scans.size(), 13631u);  // README: FLASER 13631
  RawOdometryMapOptions options;
  const RawOdometryMap map = BuildRawOdometryMap(scans, options);
  const auto counts = map.grid.CountStates();
  // A real map: many free cells, walls a few percent of the known cells, and the path length of the
  // laser trajectory equal to the README's 508 m (the same poses).
  EXPECT_GT(counts.free, 300000u);
  EXPECT_GT(counts.occupied, 5000u);
  EXPECT_LT(counts.occupied, counts.free / 5);
  double length = 0.0;
  for (std::size_t i = 1; i < map.trajectory.size(); ++i) length += (map.trajectory[i] - map.trajectory[i - 1]).norm();
  EXPECT_NEAR(length, 508.35, 0.01);
}

}  // namespace
}  // namespace semnav::io
