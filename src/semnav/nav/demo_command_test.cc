// End to end: `semnav demo --out DIR` on the built-in office, then every claim of its report checked
// again from the files it wrote (loaded with the modules' own loaders) and the simulator's world.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "semnav/core/atomic_file.h"
#include "semnav/core/testing/shared_data.h"
#include "semnav/grid/distance_transform.h"
#include "semnav/io/map_server.h"
#include "semnav/nav/semantic_map.h"
#include "semnav/objects/objects_json.h"
#include "semnav/sim/world_io.h"

namespace semnav::nav {
namespace {

namespace fs = std::filesystem;

// Distance from p (world frame) to an upright box's footprint (0 on it).
double DistanceToFootprint(const sim::WorldObject& o, const Eigen::Vector2d& p) {
  const Eigen::Vector2d local = Pose2(o.position.x(), o.position.y(), o.yaw).inverse() * p;
  return std::hypot(std::max(std::abs(local.x()) - 0.5 * o.size.x(), 0.0),
                    std::max(std::abs(local.y()) - 0.5 * o.size.y(), 0.0));
}

// Distance from a world-frame goal to the nearest true thing the command's target names: an object
// of the target's class, or the target room's outline.
double DistanceToNamedThing(const sim::World& world, const nlohmann::json& target, const Eigen::Vector2d& goal) {
  double best = std::numeric_limits<double>::infinity();
  if (target.contains("room")) {
    for (const sim::Room& room : world.rooms) {
      if (room.number == target.at("room").get<std::string>()) best = DistanceToPolygon(room.polygon, goal);
    }
    return best;
  }
  for (const sim::WorldObject& o : world.objects) {
    if (o.class_name == target.at("class").get<std::string>()) best = std::min(best, DistanceToFootprint(o, goal));
  }
  return best;
}

TEST(DemoCommand, RunsEndToEndAndEveryFigureHoldsUpFromTheFiles) {
#ifdef SEMNAV_SANITIZED
  GTEST_SKIP() << "the whole demo (771 s of simulated route, SLAM on 3857 scans, 2314 RGB-D frames) takes ~20 s in "
                  "release and 10-20x that under ASan; its stages are covered under the sanitizer by the sim, slam, "
                  "objects and nav tests";
#endif
  ::semnav::testing::TemporaryDirectory tmp;
  const fs::path out = tmp.path() / "demo";
  const auto run = ::semnav::testing::RunCommand(::semnav::testing::CliPath().string() + " demo --out " +
                                                 out.string() + " 2>&1");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  for (const char* stage : {"[1/6]", "[2/6]", "[3/6]", "[4/6]", "[5/6]", "[6/6]", "wrote"}) {
    EXPECT_NE(run.output.find(stage), std::string::npos) << stage << "\n" << run.output;
  }
  // Only the output folder is left; no dataset without --keep-dataset.
  EXPECT_EQ(std::distance(fs::directory_iterator(tmp.path()), fs::directory_iterator()), 1);
  EXPECT_FALSE(fs::exists(out / "dataset"));

  // The bundle loads back through the objects, io and nav loaders.
  const auto objects_file = objects::ReadObjectsJson(out / "objects.json");
  ASSERT_TRUE(objects_file.ok()) << objects_file.error().ToString();
  const auto map_file = io::ReadMapServerMap(out / "map.yaml");
  ASSERT_TRUE(map_file.ok()) << map_file.error().ToString();
  EXPECT_DOUBLE_EQ(map_file->metadata.resolution, 0.05);
  const auto map = LoadSemanticMap(out);
  ASSERT_TRUE(map.ok()) << map.error().ToString();
  EXPECT_EQ(map->objects.size(), objects_file->objects.size());
  EXPECT_GE(map->objects.size(), 50u);
  EXPECT_EQ(map->rooms.rooms().size(), 15u);
  EXPECT_GE(map->door_plates.size(), 5u);  // 7 measured (seed 1)

  const nlohmann::json report = nlohmann::json::parse(ReadFile(out / "report.json").value());
  // Measured (seed 1): SLAM 0.10-0.15 m mean against 5.1 m for raw odometry; precision 0.95, recall
  // 0.88 (0.92 / 0.87 once the mapping stage weighted motion-blurred frames by the odometry's turn
  // rate; 0.74-0.81 / 0.83-0.86 before; now with metric size plausibility and graded misses).
  EXPECT_LT(report["slam"]["error"]["mean_m"].get<double>(), 0.2);
  EXPECT_GT(report["slam"]["odometry_error"]["mean_m"].get<double>(), 1.0);
  EXPECT_GT(report["object_map"]["precision"].get<double>(), 0.92);
  EXPECT_GT(report["object_map"]["recall"].get<double>(), 0.84);
  EXPECT_TRUE(report["all_ok"].get<bool>());

  // Every command, re-checked: the goal keeps psi from the map's obstacles (half a cell of
  // tolerance: distances are between cell centres), lies within 1 m of a true object of the target's
  // class (or the room's true outline) in the world, the robot arrived, and its picture loads.
  const sim::World world = sim::LoadBuiltinWorld().ValueOrThrow();
  const auto& t = report["T_world_map"];
  const Pose2 T_world_map(t[0].get<double>(), t[1].get<double>(), t[2].get<double>());
  const cv::Mat distance = grid::DistanceToOccupied(map->grid);
  const double psi = report["psi_m"].get<double>();
  ASSERT_EQ(report["commands"].size(), 9u);
  bool ambiguous = false;
  for (const auto& c : report["commands"]) {
    const std::string command = c["command"].get<std::string>();
    ASSERT_TRUE(c.contains("goal")) << command << ": " << c["error"];
    const Eigen::Vector2d goal(c["goal"][0].get<double>(), c["goal"][1].get<double>());
    const CellIndex cell = map->grid.WorldToCell(goal);
    ASSERT_TRUE(map->grid.Contains(cell)) << command;
    EXPECT_GE(distance.at<float>(cell.y, cell.x) + 0.025, psi) << command;
    EXPECT_LE(DistanceToNamedThing(world, c["target"], T_world_map * goal), 1.0) << command;
    EXPECT_TRUE(c["arrived"].get<bool>()) << command;
    // Where the robot really ended (it steers by its pose in the SLAM map): near the named thing too.
    const Eigen::Vector2d end(c["drive_end_world"][0].get<double>(), c["drive_end_world"][1].get<double>());
    EXPECT_LE(DistanceToNamedThing(world, c["target"], end), 1.0) << command;
    EXPECT_GE(c["drive_min_clearance_m"].get<double>(), psi) << command;
    EXPECT_GT(c["path"].size(), 1u) << command;
    EXPECT_FALSE(cv::imread((out / c["picture"].get<std::string>()).string()).empty()) << command;
    ambiguous = ambiguous || c["reason"].get<std::string>().find("nearest by path") != std::string::npos;
  }
  EXPECT_TRUE(ambiguous) << "no command resolved an ambiguity by path length";
  EXPECT_FALSE(cv::imread((out / "semantic_map.png").string()).empty());
  EXPECT_NE(ReadFile(out / "report.md").value().find("## SLAM against ground truth"), std::string::npos);
}

TEST(DemoCommand, RefusesToReplaceAForeignFolderAndWritesNothing) {
  ::semnav::testing::TemporaryDirectory tmp;
  const fs::path out = tmp.path() / "mine";
  ASSERT_TRUE(WriteFileAtomically(out / "notes.txt", "keep me").ok());
  const auto run = ::semnav::testing::RunCommand(::semnav::testing::CliPath().string() + " demo --out " +
                                                 out.string() + " 2>&1");
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("not replacing it"), std::string::npos) << run.output;
  EXPECT_EQ(ReadFile(out / "notes.txt").value(), "keep me");
  EXPECT_EQ(std::distance(fs::directory_iterator(tmp.path()), fs::directory_iterator()), 1);
}

}  // namespace
}  // namespace semnav::nav
