// `semnav map-info map.yaml`: size, resolution, origin and free/occupied/unknown counts of a ROS
// map_server map, loaded exactly as map_server loads it (semnav/io/map_server.h).

#include <fmt/format.h>

#include "command.h"
#include "semnav/io/map_server.h"

namespace semnav::cli {
namespace {

std::string FormatMapInfo(const std::string& path, const io::MapServerMap& map) {
  const msg::OccupancyGrid& g = map.grid;
  std::size_t free = 0, occupied = 0, unknown = 0, other = 0;
  for (std::int8_t v : g.data) {
    if (v == msg::OccupancyGrid::kFree) ++free;
    else if (v == msg::OccupancyGrid::kOccupied) ++occupied;
    else if (v == msg::OccupancyGrid::kUnknown) ++unknown;
    else ++other;
  }
  const double res = g.info.resolution;
  const auto& m = map.metadata;
  std::string out = fmt::format("map: {}\n", path);
  out += fmt::format("image: {} (mode {}, negate {}, occupied_thresh {}, free_thresh {})\n", m.image.string(),
                     io::MapModeName(m.mode), m.negate ? 1 : 0, m.occupied_thresh, m.free_thresh);
  out += fmt::format("size: {} x {} cells, {:.2f} x {:.2f} m\n", g.info.width, g.info.height, g.info.width * res,
                     g.info.height * res);
  out += fmt::format("resolution: {:.3f} m/cell\n", res);
  out += fmt::format("origin: [{:.3f}, {:.3f}, {:.4f}] (x m, y m, yaw rad)\n", m.origin_x, m.origin_y, m.origin_yaw);
  const double total = static_cast<double>(g.data.size());
  out += fmt::format("cells: free {} ({:.1f}%), occupied {} ({:.1f}%), unknown {} ({:.1f}%)", free,
                     100.0 * free / total, occupied, 100.0 * occupied / total, unknown, 100.0 * unknown / total);
  if (other > 0) out += fmt::format(", intermediate 1..99 {}", other);
  return out + "\n";
}

SEMNAV_COMMAND(CommandSpec{
    "map-info", "Print size, resolution, origin and free/occupied/unknown counts of a map_server map",
    [](CLI::App& command) -> std::function<int()> {
      auto yaml = std::make_shared<std::string>();
      command.add_option("MAP", *yaml, "map_server YAML file")->required();
      return [yaml] {
        const io::MapServerMap map = io::ReadMapServerMap(*yaml).ValueOrThrow();
        fmt::print("{}", FormatMapInfo(*yaml, map));
        return kExitOk;
      };
    }});

}  // namespace
}  // namespace semnav::cli
