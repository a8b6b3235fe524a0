#include "semnav/nav/semantic_map.h"

#include <cmath>

#include "semnav/io/map_server.h"
#include "semnav/nav/rooms_json.h"
#include "semnav/objects/objects_json.h"

namespace semnav::nav {

bool FootprintContains(const MappedObject& o, const Eigen::Vector2d& p, double margin) {
  const Eigen::Vector2d d = p - o.position.head<2>();
  const double c = std::cos(o.yaw);
  const double s = std::sin(o.yaw);
  const double along = c * d.x() + s * d.y();
  const double across = -s * d.x() + c * d.y();
  return std::abs(along) <= 0.5 * o.size.x() + margin && std::abs(across) <= 0.5 * o.size.y() + margin;
}

Result<SemanticMap> LoadSemanticMap(const std::filesystem::path& bundle) {
  if (!std::filesystem::is_directory(bundle)) {
    return MakeError(ErrorCode::kNotFound, "not a semantic map bundle folder (map.yaml + objects.json)")
        .WithFile(bundle.string());
  }
  auto map_file = io::ReadMapServerMap(bundle / "map.yaml");
  if (!map_file.ok()) return map_file.error();
  auto grid = grid::OccupancyGrid::FromMessage(map_file->grid, grid::OccupancyGridOptions{});
  if (!grid.ok()) return Error(grid.error()).WithFile((bundle / "map.yaml").string());
  auto objects_file = objects::ReadObjectsJson(bundle / "objects.json");
  if (!objects_file.ok()) return objects_file.error();
  SemanticMap map;
  map.grid = std::move(grid).value();
  map.objects = std::move(objects_file->objects);
  if (std::filesystem::exists(bundle / kRoomsFileName)) {
    auto rooms = ReadRoomsJson(bundle / kRoomsFileName);
    if (!rooms.ok()) return rooms.error();
    map.rooms = RoomTable(std::move(rooms->rooms));
    map.door_plates = std::move(rooms->door_plates);
  }
  return map;
}

}  // namespace semnav::nav
