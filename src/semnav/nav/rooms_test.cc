#include "semnav/nav/rooms.h"

#include <gtest/gtest.h>

#include <cmath>

#include "semnav/core/angle.h"

namespace semnav::nav {
namespace {

// The south rooms of the built-in office world (data/worlds/office.yaml): 6 m wide, 5 m deep, along
// a corridor at y = 5 .. 7; and their northern counterparts 806 ...
RoomTable OfficeTable() {
  std::vector<RoomEntry> rooms;
  for (int i = 0; i < 5; ++i) {
    const double x0 = 6.0 * i;
    rooms.push_back({std::to_string(801 + i), "", {{x0, 0}, {x0 + 6, 0}, {x0 + 6, 5}, {x0, 5}}});
    rooms.push_back({std::to_string(806 + i), "", {{x0, 13}, {x0 + 6, 13}, {x0 + 6, 18}, {x0, 18}}});
  }
  return RoomTable(rooms);
}

std::vector<DoorPlateReading> Reads(const std::string& text, const Eigen::Vector3d& plate, int count) {
  std::vector<DoorPlateReading> reads;
  for (int i = 0; i < count; ++i) {
    // A little position noise; the camera straight in front of the plate, in the corridor.
    reads.push_back({plate + Eigen::Vector3d(0.02 * (i % 3 - 1), 0.01 * (i % 2), 0.0), text,
                     Eigen::Vector2d(plate.x(), 6.5)});
  }
  return reads;
}

void Append(std::vector<DoorPlateReading>& to, const std::vector<DoorPlateReading>& more) {
  to.insert(to.end(), more.begin(), more.end());
}

TEST(RoomTable, PolygonQueries) {
  const RoomTable table = OfficeTable();
  ASSERT_NE(table.RoomAt({27, 2}), nullptr);
  EXPECT_EQ(table.RoomAt({27, 2})->number, "805");
  EXPECT_EQ(table.RoomAt({27, 6}), nullptr);  // the corridor
  EXPECT_NEAR(DistanceToPolygon(table.Find("805")->polygon, {27, 6}), 1.0, 1e-12);
  EXPECT_EQ(DistanceToPolygon(table.Find("805")->polygon, {27, 2}), 0.0);
  EXPECT_EQ(table.Find("899"), nullptr);
}

TEST(DoorPlates, MisreadNumbersAreRejectedByTheRoomTable) {
  const Eigen::Vector3d plate_805(27.7, 5.07, 1.5);
  const Eigen::Vector3d plate_804(21.7, 5.07, 1.5);
  std::vector<DoorPlateReading> readings;
  Append(readings, Reads("805", plate_805, 5));
  Append(readings, Reads("895", plate_805, 1));  // not a room of this building
  Append(readings, Reads("806", plate_805, 1));  // a room, but across the corridor 8 m away
  Append(readings, Reads("804", plate_804, 3));
  Append(readings, Reads("805", plate_804, 1));  // 805 is next door: 2.3 m from this plate
  const auto fusion = FuseDoorPlates(readings, OfficeTable(), DoorPlateFusionOptions{});
  ASSERT_TRUE(fusion.ok());
  ASSERT_EQ(fusion->plates.size(), 2u);
  const DoorPlate& p805 = fusion->plates[0];
  EXPECT_EQ(p805.number, "805");
  EXPECT_EQ(p805.votes, 5);
  EXPECT_EQ(p805.reads, 7);
  EXPECT_NEAR((p805.position - plate_805).norm(), 0.0, 0.03);
  EXPECT_NEAR(p805.facing_yaw, kPi / 2.0, 0.01);  // the plate faces the corridor
  EXPECT_EQ(fusion->plates[1].number, "804");
  EXPECT_EQ(fusion->plates[1].votes, 3);
  ASSERT_EQ(fusion->rejected.size(), 3u);
  EXPECT_NE(fusion->rejected[0].reason.find("'895' is not in the room-number table"), std::string::npos);
  EXPECT_NE(fusion->rejected[1].reason.find("from room 806"), std::string::npos);
  EXPECT_NE(fusion->rejected[2].reason.find("from room 805"), std::string::npos);
}

TEST(DoorPlates, WithoutPolygonsOnlyTheNumberIsChecked) {
  RoomTable numbers_only({{"805", "", {}}, {"806", "", {}}});
  std::vector<DoorPlateReading> readings = Reads("805", {27.7, 5.07, 1.5}, 3);
  Append(readings, Reads("806", {27.7, 5.07, 1.5}, 1));  // outvoted
  Append(readings, Reads("811", {4.0, 7.0, 1.5}, 4));    // not in this table
  const auto fusion = FuseDoorPlates(readings, numbers_only, DoorPlateFusionOptions{});
  ASSERT_TRUE(fusion.ok());
  ASSERT_EQ(fusion->plates.size(), 1u);
  EXPECT_EQ(fusion->plates[0].number, "805");
  EXPECT_EQ(fusion->plates[0].votes, 3);
}

TEST(DoorPlates, TiesAndSingleReadsAreNotTrusted) {
  std::vector<DoorPlateReading> readings;
  Append(readings, Reads("802", {12.0, 5.07, 1.5}, 2));  // on the 802 / 803 wall: both pass the check
  Append(readings, Reads("803", {12.0, 5.07, 1.5}, 2));
  Append(readings, Reads("801", {3.7, 5.07, 1.5}, 1));   // read once: below min_votes
  const auto fusion = FuseDoorPlates(readings, OfficeTable(), DoorPlateFusionOptions{});
  ASSERT_TRUE(fusion.ok());
  EXPECT_TRUE(fusion->plates.empty());
  EXPECT_EQ(fusion->rejected.size(), 2u);
}

}  // namespace
}  // namespace semnav::nav
