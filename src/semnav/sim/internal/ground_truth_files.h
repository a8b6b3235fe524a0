#pragma once

// Ground-truth and calibration files of a simulated dataset (docs/DATASET.md).

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "semnav/core/error.h"
#include "semnav/sim/world.h"

namespace semnav::sim::internal {

// {"schema_version": 1, "frame": "map", "objects": [{"id", "class", "position" (box centre), "size",
// "yaw", "room"}]}: the schema the object map writes too.
nlohmann::json ObjectsJson(const World& world);
// Rooms (number, name, polygon) and doors (room, centre, width, plate position and facing).
nlohmann::json RoomsJson(const World& world);
// ROS camera_calibration YAML (what camera_info_manager reads).
std::string CameraInfoYaml(const std::string& name, const PinholeIntrinsics& k);
// T_base_link_camera_optical as translation + quaternion + 4x4 matrix.
std::string ExtrinsicsYaml(const Pose3& T_base_camera);
// map_server YAML + PGM of walls and floor-standing objects at `resolution` (free inside the walls'
// bounding box, occupied where a wall or an object stands).
Status WriteOccupancyMap(const World& world, double resolution, const std::filesystem::path& yaml_path);

}  // namespace semnav::sim::internal
