#pragma once

// Rooms and door plates (seed 003): the robot reads room numbers off door plates; "only the numbers
// and sequence [that] conform to the room number table" are recorded. semnav's version:
//  * RoomTable: the building's room numbers, optionally with each room's floor polygon (the plan);
//  * a plate reading is accepted only if (1) its number is in the table and (2) the plate hangs
//    beside that room: within max_distance_to_room of the room's polygon, when the table has one
//    (the "sequence" check: a plate's place along the corridor must fit its number);
//  * readings of one physical plate are clustered by position and the accepted numbers vote; the
//    winner needs min_votes and more than min_vote_share of the accepted reads. A number won by two
//    plates is kept on the one with more votes.
// So a misread ("895", or "806" read on 805's door) is rejected and "go to room 805" still resolves.

#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

#include "semnav/core/error.h"
#include "semnav/core/polygon.h"

namespace semnav::nav {

struct RoomEntry {
  std::string number;                    // "805"
  std::string name;                      // "office 805" (may be empty)
  std::vector<Eigen::Vector2d> polygon;  // floor outline in the map frame (may be empty)
};

class RoomTable {
 public:
  RoomTable() = default;
  explicit RoomTable(std::vector<RoomEntry> rooms) : rooms_(std::move(rooms)) {}
  const std::vector<RoomEntry>& rooms() const { return rooms_; }
  bool empty() const { return rooms_.empty(); }
  const RoomEntry* Find(const std::string& number) const;
  // The room whose polygon contains p (even-odd rule), or nullptr.
  const RoomEntry* RoomAt(const Eigen::Vector2d& p) const;
  std::vector<std::string> Numbers() const;

 private:
  std::vector<RoomEntry> rooms_;
};

// One door-plate text detection projected into the map.
struct DoorPlateReading {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // the plate in the map frame
  std::string text;                                    // what was read
  Eigen::Vector2d viewpoint = Eigen::Vector2d::Zero(); // camera position when read (the plate faces it)
};

// A fused door plate.
struct DoorPlate {
  std::string number;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // mean of the accepted readings
  double facing_yaw = 0.0;                             // mean direction from the plate to its viewpoints
  int votes = 0;                                       // accepted readings of `number`
  int reads = 0;                                       // all readings of this plate
};

struct DoorPlateFusionOptions {
  double cluster_radius = 0.6;        // m: readings closer than this to a plate's mean are that plate
  double max_distance_to_room = 0.75; // m: check (2); <= 0 turns it off
  int min_votes = 2;
  double min_vote_share = 0.5;        // the winner needs more than this share of accepted reads
  Status Validate() const;
};

// Why a reading or a plate was rejected (for reports and tests).
struct PlateRejection {
  std::string text;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  std::string reason;
};

struct DoorPlateFusion {
  std::vector<DoorPlate> plates;
  std::vector<PlateRejection> rejected;
};

// Clusters readings into plates and votes, checking each reading against `table` (see above).
Result<DoorPlateFusion> FuseDoorPlates(const std::vector<DoorPlateReading>& readings, const RoomTable& table,
                                       const DoorPlateFusionOptions& options);

}  // namespace semnav::nav
