#pragma once

// What navigation needs from the semantic map (seed 001 eq. 4: occupancy grid + objects), plus the
// rooms of seed 003 (room-number table and fused door plates).
// TODO(objects): SemanticObject mirrors one entry of the bundle's objects.json; when the objects
// module's bundle loader lands, this view is replaced by its type.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "semnav/grid/occupancy_grid.h"
#include "semnav/nav/rooms.h"

namespace semnav::nav {

struct SemanticObject {
  int id = 0;
  std::string class_name;                              // COCO name
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // box centre, map frame
  Eigen::Vector3d size = Eigen::Vector3d::Zero();      // along the yaw, across, up
  double yaw = 0.0;
  double confidence = 1.0;
  int observations = 0;

  double BottomZ() const { return position.z() - 0.5 * size.z(); }
  double TopZ() const { return position.z() + 0.5 * size.z(); }
  // Whether the map-frame point p lies on the object's footprint, grown by `margin` on every side.
  bool FootprintContains(const Eigen::Vector2d& p, double margin = 0.0) const;
};

struct SemanticMap {
  grid::OccupancyGrid grid{grid::OccupancyGridOptions{}};
  std::vector<SemanticObject> objects;
  RoomTable rooms;                 // the building's room-number table (may be empty)
  std::vector<DoorPlate> door_plates;
};

}  // namespace semnav::nav
