#pragma once

// What navigation needs from the semantic map (seed 001 eq. 4: occupancy grid + objects), plus the
// rooms of seed 003 (room-number table and fused door plates). Objects are the object map's own
// type (objects/mapped_object.h: centre position, size along the yaw, yaw).

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

#include "semnav/core/error.h"
#include "semnav/grid/occupancy_grid.h"
#include "semnav/nav/rooms.h"
#include "semnav/objects/mapped_object.h"

namespace semnav::nav {

using objects::MappedObject;

inline double BottomZ(const MappedObject& o) { return o.position.z() - 0.5 * o.size.z(); }
inline double TopZ(const MappedObject& o) { return o.position.z() + 0.5 * o.size.z(); }
// Whether the map-frame point p lies on the object's footprint, grown by `margin` on every side.
bool FootprintContains(const MappedObject& o, const Eigen::Vector2d& p, double margin = 0.0);

struct SemanticMap {
  grid::OccupancyGrid grid{grid::OccupancyGridOptions{}};
  std::vector<MappedObject> objects;
  RoomTable rooms;                 // the building's room-number table (may be empty)
  std::vector<DoorPlate> door_plates;
};

// A semantic map bundle folder: map.yaml + map.pgm (map_server), objects.json (objects module) and,
// optionally, rooms.json (rooms_json.h). Errors name the file.
Result<SemanticMap> LoadSemanticMap(const std::filesystem::path& bundle);

}  // namespace semnav::nav
