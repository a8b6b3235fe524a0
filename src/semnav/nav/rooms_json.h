#pragma once

// rooms.json, the rooms part of a semantic map bundle (nav's file beside objects.json):
//   {"schema_version": 1, "frame": "map",
//    "rooms": [{"number": "805", "name": "office 805", "polygon": [[x, y], ...]}],
//    "door_plates": [{"number": "805", "position": [x, y, z], "facing_yaw": 1.57, "votes": 5, "reads": 6}]}
// "rooms" is the room-number table (seed 003), "door_plates" the fused plates (rooms.h). The
// simulator's ground_truth/rooms.json (its "doors" with their plates) is read too: each door's plate
// becomes a DoorPlate with 0 votes (known from the plan, not read). Unknown keys
// and bad fields are errors naming the field: "rooms.json: door_plates[1].position: expected 3 numbers".

#include <filesystem>
#include <string>
#include <vector>

#include "semnav/core/error.h"
#include "semnav/nav/rooms.h"

namespace semnav::nav {

inline constexpr const char* kRoomsFileName = "rooms.json";
inline constexpr int kRoomsSchemaVersion = 1;

struct RoomsFile {
  std::vector<RoomEntry> rooms;
  std::vector<DoorPlate> door_plates;
};

Result<RoomsFile> ParseRoomsJson(const std::string& text, const std::string& source);
Result<RoomsFile> ReadRoomsJson(const std::filesystem::path& path);
std::string RoomsToJson(const RoomsFile& file);
Status WriteRoomsJson(const std::filesystem::path& path, const RoomsFile& file);

}  // namespace semnav::nav
