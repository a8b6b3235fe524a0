#include "semnav/sim/world_io.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace semnav::sim {
namespace {

// A small valid world that each broken case below changes in one place.
const char* kSmallWorld = R"(name: small
walls:
  - {points: [[0, 0], [6, 0], [6, 4], [0, 4]], closed: true, thickness: 0.1}
  - {points: [[3, 0], [3, 4]], thickness: 0.1}
rooms:
  - {number: "801", polygon: [[0, 0], [3, 0], [3, 4], [0, 4]]}
  - {number: "802", polygon: [[3, 0], [6, 0], [6, 4], [3, 4]]}
doors:
  - {room: "802", center: [3, 2], width: 1.0, plate_facing_deg: 180}
objects:
  - {class: chair, position: [1, 1, 0], yaw_deg: 0, size: [0.5, 0.5, 0.9]}
  - {class: dining table, position: [4.5, 1, 0], size: [1.2, 0.8, 0.75]}
  - {class: cup, position: [4.5, 1, 0.75], size: [0.09, 0.09, 0.11]}
route:
  waypoints: [[1, 2], [5, 2]]
)";

Error ParseError(const std::string& yaml) {
  Result<World> world = ParseWorld(yaml, "broken.yaml");
  EXPECT_FALSE(world.ok()) << "expected an error for:\n" << yaml;
  return world.ok() ? Error{} : world.error();
}

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

TEST(WorldIoTest, SmallWorldParses) {
  Result<World> world = ParseWorld(kSmallWorld, "small.yaml");
  ASSERT_TRUE(world.ok()) << world.error().ToString();
  // The door splits the divider into two pieces: 4 outer + 2.
  EXPECT_EQ(world->walls.size(), 6u);
  ASSERT_EQ(world->doors.size(), 1u);
  // The plate hangs on the west face of the divider (facing 180 deg), beside the opening.
  EXPECT_LT(world->doors[0].plate_center.x(), 3.0 - 0.05);
  EXPECT_NEAR(world->doors[0].plate_center.z(), 1.5, 1e-9);
  EXPECT_EQ(world->objects[2].class_id, 41);  // COCO "cup"
  EXPECT_EQ(world->RoomAt({1, 1})->number, "801");
}

TEST(WorldIoTest, BuiltinWorldMeetsTheBrief) {
  Result<World> world = LoadBuiltinWorld();
  ASSERT_TRUE(world.ok()) << world.error().ToString();
  EXPECT_GE(world->rooms.size(), 6u);
  EXPECT_GE(world->objects.size(), 40u);
  std::set<std::string> classes;
  std::map<std::string, std::set<std::string>> rooms_of_class;
  bool cup_on_table = false;
  for (const WorldObject& o : world->objects) {
    classes.insert(o.class_name);
    const Room* room = world->RoomAt(o.Center().head<2>());
    if (room) rooms_of_class[o.class_name].insert(room->number);
    if (o.class_name == "cup" && o.position.z() > 0.5) cup_on_table = true;
  }
  EXPECT_GE(classes.size(), 10u);
  EXPECT_GE(rooms_of_class["chair"].size(), 3u);
  EXPECT_GE(rooms_of_class["tv"].size(), 3u);
  EXPECT_TRUE(cup_on_table);
  std::set<std::string> plates;
  for (const Door& d : world->doors) plates.insert(d.room_number);
  for (int n = 801; n <= 815; ++n) EXPECT_TRUE(plates.count(std::to_string(n))) << n;
  EXPECT_GE(world->route.size(), 20u);
}

TEST(WorldIoTest, UnknownKeyNamesFieldAndLine) {
  const Error e = ParseError(Replace(kSmallWorld, "yaw_deg: 0,", "yaw_degrees: 0,"));
  EXPECT_EQ(e.field, "objects[0].yaw_degrees");
  EXPECT_EQ(e.line, 11);
  EXPECT_EQ(e.file, "broken.yaml");
  EXPECT_NE(e.ToString().find("broken.yaml:11: objects[0].yaw_degrees: unknown key"), std::string::npos) << e.ToString();
}

TEST(WorldIoTest, UnknownTopLevelKey) { EXPECT_EQ(ParseError(std::string(kSmallWorld) + "lights: 3\n").field, "lights"); }

TEST(WorldIoTest, MissingRequiredField) {
  EXPECT_EQ(ParseError(Replace(kSmallWorld, "size: [0.5, 0.5, 0.9]", "")).field, "objects[0].size");
  EXPECT_EQ(ParseError(Replace(kSmallWorld, "route:\n  waypoints: [[1, 2], [5, 2]]\n", "")).field, "route");
}

TEST(WorldIoTest, NotACocoClass) {
  const Error e = ParseError(Replace(kSmallWorld, "class: chair", "class: sofa"));
  EXPECT_EQ(e.field, "objects[0].class");
  EXPECT_NE(e.message.find("COCO"), std::string::npos);
}

TEST(WorldIoTest, BadNumbers) {
  EXPECT_EQ(ParseError(Replace(kSmallWorld, "[0.5, 0.5, 0.9]", "[0.5, -0.5, 0.9]")).field, "objects[0].size");
  EXPECT_EQ(ParseError(Replace(kSmallWorld, "[0.5, 0.5, 0.9]", "[0.5, 0.5]")).field, "objects[0].size");
  EXPECT_EQ(ParseError(Replace(kSmallWorld, "yaw_deg: 0", "yaw_deg: north")).field, "objects[0].yaw_deg");
  EXPECT_EQ(ParseError(Replace(kSmallWorld, "thickness: 0.1}\n  - {points: [[3", "thickness: 0}\n  - {points: [[3")).field,
            "walls[0].thickness");
  EXPECT_EQ(ParseError(Replace(kSmallWorld, "position: [1, 1, 0]", "position: [1, 1, 2.4]")).field, "objects[0].position");
}

TEST(WorldIoTest, DoorProblems) {
  EXPECT_EQ(ParseError(Replace(kSmallWorld, "center: [3, 2]", "center: [1.5, 2]")).field, "doors[0].center");
  EXPECT_EQ(ParseError(Replace(kSmallWorld, "room: \"802\"", "room: \"899\"")).field, "doors[0].room");
}

TEST(WorldIoTest, RoomProblems) {
  EXPECT_EQ(ParseError(Replace(kSmallWorld, "number: \"802\"", "number: \"801\"")).field, "rooms[1].number");
  EXPECT_EQ(ParseError(Replace(kSmallWorld, "[[0, 0], [3, 0], [3, 4], [0, 4]]", "[[0, 0], [3, 0]]")).field,
            "rooms[0].polygon");
}

TEST(WorldIoTest, SensorProblems) {
  const std::string with_sensors = std::string(kSmallWorld) +
                                   "sensors:\n  laser: {beams: 1}\n";
  EXPECT_EQ(ParseError(with_sensors).field, "sensors.laser.beams");
  EXPECT_EQ(ParseError(std::string(kSmallWorld) + "sensors:\n  rgbd: {mount: {xyz: [0, 0, 1], tilt: 10}}\n").field,
            "sensors.rgbd.mount.tilt");
  EXPECT_EQ(ParseError(std::string(kSmallWorld) + "robot: {wheel_diameter: -0.1}\n").field, "robot.wheel_diameter");
}

TEST(WorldIoTest, YamlSyntaxErrorHasLine) {
  const Error e = ParseError(Replace(kSmallWorld, "name: small", "name: [small"));
  EXPECT_EQ(e.file, "broken.yaml");
  EXPECT_GT(e.line, 0);
}

TEST(WorldIoTest, RouteFile) {
  Result<Route> route = ParseRoute("start_yaw_deg: 90\nwaypoints: [[0, 0], [1, 0], [1, 1]]\n", "route.yaml");
  ASSERT_TRUE(route.ok()) << route.error().ToString();
  EXPECT_EQ(route->waypoints.size(), 3u);
  EXPECT_NEAR(route->start_yaw, kPi / 2, 1e-12);
  EXPECT_EQ(ParseRoute("waypoints: [[0, 0]]\n", "route.yaml").error().field, "waypoints");
}

}  // namespace
}  // namespace semnav::sim
