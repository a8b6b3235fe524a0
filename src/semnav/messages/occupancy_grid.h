#pragma once

// nav_msgs/OccupancyGrid: the exchange format between the grid, io (map_server files), SLAM output and
// navigation. Row-major, row 0 is the row nearest the origin (lowest y), column 0 the lowest x; cell
// (i, j) covers the square [origin + (i, j) * resolution, origin + (i + 1, j + 1) * resolution) in the
// origin's frame (the origin pose may carry a yaw, as map_server's does).
// Values: -1 unknown, 0 free ... 100 occupied (probability in percent).

#include <cstdint>
#include <vector>

#include "semnav/core/pose3.h"
#include "semnav/messages/header.h"

namespace semnav::msg {

struct MapMetaData {
  Time map_load_time;
  float resolution = 0.05f;  // m / cell
  std::uint32_t width = 0;   // cells along x
  std::uint32_t height = 0;  // cells along y
  Pose3 origin;              // pose of cell (0, 0)'s lower-left corner in the map frame
};

struct OccupancyGrid {
  static constexpr std::int8_t kUnknown = -1;
  static constexpr std::int8_t kFree = 0;
  static constexpr std::int8_t kOccupied = 100;

  Header header;  // frame_id: "map"
  MapMetaData info;
  std::vector<std::int8_t> data;

  std::int8_t at(std::uint32_t x, std::uint32_t y) const { return data[static_cast<std::size_t>(y) * info.width + x]; }
  std::int8_t& at(std::uint32_t x, std::uint32_t y) { return data[static_cast<std::size_t>(y) * info.width + x]; }
};

}  // namespace semnav::msg
