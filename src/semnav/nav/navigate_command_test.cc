// End to end: `semnav navigate` on a bundle written to a temporary folder.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "semnav/core/testing/shared_data.h"
#include "semnav/io/map_server.h"
#include "semnav/nav/costmap.h"
#include "semnav/nav/rooms_json.h"
#include "semnav/nav/testing/grid_builders.h"
#include "semnav/objects/objects_json.h"

namespace semnav::nav {
namespace {

namespace fs = std::filesystem;

objects::MappedObject Object(const std::string& id, const std::string& cls, Eigen::Vector3d c, Eigen::Vector3d size) {
  objects::MappedObject o;
  o.id = id;
  o.class_name = cls;
  o.position = c;
  o.size = size;
  o.observations = 5;
  return o;
}

class NavigateCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    // 6 m x 4 m at 5 cm; a closet (walls round x 4.5 .. 5.5, y 0 .. 1.5) nobody can enter.
    grid_ = std::make_unique<grid::OccupancyGrid>(testing::EmptyRoom(120, 80, 0.05));
    testing::FillBox(*grid_, {4.5, 0.0}, {4.55, 1.5});
    testing::FillBox(*grid_, {4.5, 1.45}, {5.99, 1.5});
    testing::FillBox(*grid_, {2.8, 2.8}, {3.2, 3.2});  // a chair's footprint
    ASSERT_TRUE(io::WriteMapServerMap(bundle() / "map.yaml", grid_->ToMessage()).ok());
    objects::ObjectMapFile file;
    file.objects = {Object("chair_1", "chair", {3.0, 3.0, 0.45}, {0.4, 0.4, 0.9}),
                    Object("bottle_1", "bottle", {2.0, 1.0, 0.14}, {0.08, 0.08, 0.28}),
                    Object("vase_1", "vase", {5.2, 0.7, 0.25}, {0.25, 0.25, 0.5})};  // in the closet
    ASSERT_TRUE(objects::WriteObjectsJson(bundle() / "objects.json", file).ok());
    RoomsFile rooms;
    rooms.rooms = {{"805", "office 805", {{0, 0}, {6, 0}, {6, 4}, {0, 4}}}};
    DoorPlate plate;
    plate.number = "805";
    plate.position = {0.03, 2.0, 1.5};  // on the west wall, facing east
    plate.votes = plate.reads = 4;
    rooms.door_plates = {plate};
    ASSERT_TRUE(WriteRoomsJson(bundle() / kRoomsFileName, rooms).ok());
  }
  fs::path bundle() const { return dir_.path() / "bundle"; }
  ::semnav::testing::CommandResult Navigate(const std::string& args) {
    return ::semnav::testing::RunCommand(::semnav::testing::CliPath().string() + " navigate " + bundle().string() +
                                         " " + args + " 2>&1");
  }
  ::semnav::testing::TemporaryDirectory dir_;
  std::unique_ptr<grid::OccupancyGrid> grid_;
};

TEST_F(NavigateCommand, FindsTheBottleAndWritesJsonAndPng) {
  const fs::path json_path = dir_.path() / "answer.json";
  const fs::path png_path = dir_.path() / "path.png";
  const auto run = Navigate("--from 0.5,3.5,0 --command 'find a bottle' --json " + json_path.string() + " --out " +
                            png_path.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("bottle bottle_1 at (2.00, 1.00): the only bottle in the map"), std::string::npos)
      << run.output;
  std::ifstream in(json_path);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["command"], "find a bottle");
  EXPECT_EQ(j["target"]["id"], "bottle_1");
  EXPECT_EQ(j["target"]["class"], "bottle");
  const Eigen::Vector2d goal(j["goal"][0].get<double>(), j["goal"][1].get<double>());
  EXPECT_LT((goal - Eigen::Vector2d(2.0, 1.0)).norm(), 1.0);
  const Costmap costmap(*grid_, CostmapOptions{});
  EXPECT_GE(costmap.DistanceToObstacle(costmap.WorldToCell(goal)), 0.2 - 1e-9);
  ASSERT_GE(j["path"].size(), 2u);
  EXPECT_DOUBLE_EQ(j["path"][0][0].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(j["path"].back()[0].get<double>(), goal.x());
  EXPECT_GT(j["length_m"].get<double>(), (goal - Eigen::Vector2d(0.5, 3.5)).norm() - 1e-9);
  EXPECT_GT(fs::file_size(png_path), 1000u);
}

TEST_F(NavigateCommand, GoesToARoomByItsDoorPlate) {
  const auto run = Navigate("--from 3,2 --command 'go to room 805'");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("room 805: its door plate at (0.03, 2.00)"), std::string::npos) << run.output;
}

TEST_F(NavigateCommand, EveryFailureExitsNonZeroWithAClearMessage) {
  const fs::path json_path = dir_.path() / "never.json";
  struct Case {
    std::string args;
    int exit_code;
    std::string message;
  };
  const std::vector<Case> cases = {
      {"--from 0.5,3.5 --command 'find a toilet'", 2, "the map holds no toilet; it holds: bottle, chair, vase"},
      {"--from 0.5,3.5 --command 'find a unicorn'", 2, "names no known object or room"},
      {"--from 0.5,3.5 --command 'find a unicorn'", 2, "the map holds: bottle, chair, vase"},
      {"--from 0.02,0.02 --command 'find a bottle'", 2, "start (0.02, 0.02) is on an obstacle"},
      {"--from 3.0,3.0 --command 'find a bottle'", 2, "start (3.00, 3.00) is on an obstacle"},
      {"--from 0.5,3.5 --command 'find a vase'", 2, "no vase can be reached"},
      {"--from 0.5,3.5 --command 'go to room 806'", 2, "room 806: no door plate was read for it"},
      {"--from 0.5 --command 'find a bottle'", 1, "--from: expected X,Y or X,Y,YAW"},
      {"--from nan,3.5 --command 'find a bottle'", 1, "--from: expected X,Y or X,Y,YAW (finite numbers"},
      {"--from 0.5,3.5 --command 'find a bottle' --planner rrt", 2, "unknown planner 'rrt' (known: astar, dijkstra)"},
  };
  for (const Case& c : cases) {
    const auto run = Navigate(c.args + " --json " + json_path.string());
    EXPECT_EQ(run.exit_code, c.exit_code) << c.args << "\n" << run.output;
    EXPECT_NE(run.output.find(c.message), std::string::npos) << c.args << "\n" << run.output;
    EXPECT_EQ(run.output.find('\n'), run.output.size() - 1) << "one line: " << run.output;
    EXPECT_FALSE(fs::exists(json_path)) << "a failed command wrote " << json_path;
  }
  const auto missing = ::semnav::testing::RunCommand(::semnav::testing::CliPath().string() + " navigate " +
                                                     (dir_.path() / "nope").string() + " --from 1,1 --command x 2>&1");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.output.find("not a semantic map bundle folder"), std::string::npos) << missing.output;
}

}  // namespace
}  // namespace semnav::nav
