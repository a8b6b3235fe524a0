#include "semnav/nav/rooms_json.h"

#include <gtest/gtest.h>

namespace semnav::nav {
namespace {

TEST(RoomsJson, RoundTrip) {
  RoomsFile file;
  file.rooms = {{"805", "office 805", {{24, 0}, {30, 0}, {30, 5}, {24, 5}}}, {"806", "", {}}};
  DoorPlate plate;
  plate.number = "805";
  plate.position = {27.6, 5.07, 1.5};
  plate.facing_yaw = 1.5;
  plate.votes = 4;
  plate.reads = 6;
  file.door_plates = {plate};
  const auto back = ParseRoomsJson(RoomsToJson(file), "rooms.json");
  ASSERT_TRUE(back.ok()) << back.error().ToString();
  ASSERT_EQ(back->rooms.size(), 2u);
  EXPECT_EQ(back->rooms[0].polygon.size(), 4u);
  EXPECT_EQ(back->rooms[1].number, "806");
  ASSERT_EQ(back->door_plates.size(), 1u);
  EXPECT_EQ(back->door_plates[0].votes, 4);
  EXPECT_DOUBLE_EQ(back->door_plates[0].position.x(), 27.6);
}

TEST(RoomsJson, ReadsTheSimulatorsGroundTruthDoors) {
  const auto file = ParseRoomsJson(
      R"({"schema_version": 1, "frame": "map", "rooms": [{"number": "805", "name": "office 805",
          "polygon": [[24, 0], [30, 0], [30, 5], [24, 5]]}],
          "doors": [{"room": "805", "center": [27, 5], "width": 1.0,
                     "plate": {"text": "805", "position": [27.75, 5.07, 1.5], "facing_yaw": 1.5708}}]})",
      "rooms.json");
  ASSERT_TRUE(file.ok()) << file.error().ToString();
  ASSERT_EQ(file->door_plates.size(), 1u);
  EXPECT_EQ(file->door_plates[0].number, "805");
  EXPECT_EQ(file->door_plates[0].votes, 0);
}

TEST(RoomsJson, FieldLevelErrors) {
  const auto bad_position = ParseRoomsJson(
      R"({"schema_version": 1, "door_plates": [{"number": "805", "position": [1, 2], "facing_yaw": 0}]})", "r.json");
  ASSERT_FALSE(bad_position.ok());
  EXPECT_EQ(bad_position.error().ToString(), "r.json: door_plates[0].position: expected an array of 3 numbers");
  const auto typo = ParseRoomsJson(R"({"schema_version": 1, "romos": []})", "r.json");
  EXPECT_EQ(typo.error().ToString(), "r.json: romos: unknown key");
  const auto version = ParseRoomsJson(R"({"schema_version": 2})", "r.json");
  EXPECT_NE(version.error().ToString().find("schema_version: unsupported"), std::string::npos);
  const auto syntax = ParseRoomsJson("{", "r.json");
  EXPECT_EQ(syntax.error().code, ErrorCode::kParseError);
}

}  // namespace
}  // namespace semnav::nav
