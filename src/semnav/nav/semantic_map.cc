#include "semnav/nav/semantic_map.h"

#include <cmath>

#include "semnav/nav/rooms_json.h"
#include "semnav/objects/semantic_map_bundle.h"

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
  // map.yaml + objects.json are the objects module's bundle (read by its loader); rooms.json is nav's.
  auto file = objects::ReadSemanticMapBundle(bundle);
  if (!file.ok()) return file.error();
  auto grid = grid::OccupancyGrid::FromMessage(file->grid, grid::OccupancyGridOptions{});
  if (!grid.ok()) return Error(grid.error()).WithFile((bundle / "map.yaml").string());
  SemanticMap map;
  map.grid = std::move(grid).value();
  map.objects = std::move(file->objects.objects);
  if (std::filesystem::exists(bundle / kRoomsFileName)) {
    auto rooms = ReadRoomsJson(bundle / kRoomsFileName);
    if (!rooms.ok()) return rooms.error();
    map.rooms = RoomTable(std::move(rooms->rooms));
    map.door_plates = std::move(rooms->door_plates);
  }
  return map;
}

}  // namespace semnav::nav
