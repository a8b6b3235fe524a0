#pragma once

// ROS map_server map files: a YAML description plus an image, read as ROS1 map_server (noetic
// image_loader.cpp + main.cpp) loads them and written as map_saver writes them.
//
// YAML fields (all required except mode, as in map_server; an unknown key is an error, semnav's rule):
//   image: map.pgm            relative paths are resolved against the YAML file's folder
//   resolution: 0.05          metres per cell, > 0
//   origin: [x, y, yaw]       pose of the lower-left pixel's lower-left corner in the map frame
//   negate: 0                 0/1 (or false/true)
//   occupied_thresh: 0.65     in [0, 1], > free_thresh
//   free_thresh: 0.196        in [0, 1]
//   mode: trinary             trinary (default) | scale | raw
//
// Loading a pixel (value v in 0..255; for colour images the mean of the channels, alpha included in
// trinary mode and excluded otherwise, as map_server does):
//   if negate: v = 255 - v
//   raw:      cell = v (stored in the int8 data as map_server does: 0..100 are probabilities, other
//             values wrap, e.g. 255 -> -1)
//   p = (255 - v) / 255
//   p > occupied_thresh -> 100;  p < free_thresh -> 0;
//   otherwise trinary (or a transparent pixel) -> -1, scale -> (int) (99 * (p - free) / (occ - free)).
// Image row 0 is the TOP of the map (max y): the grid's row j is image row height - 1 - j.
// (nav2_map_server's map_io.cpp differs in scale mode, rint(100 * ratio), and raw mode, which ignores
// negate and maps values > 100 to -1; semnav follows ROS1.)
//
// Writing (map_saver): trinary PGM, cell in [0, free_threshold] -> 254, cell >= occupied_threshold
// (and <= 100) -> 0, anything else (unknown -1, values in between) -> 205; YAML with negate 0,
// occupied_thresh 0.65, free_thresh 0.196 (so 254 loads as free, 0 as occupied, 205 as unknown) and
// the same printf formats (resolution %f, origin [%f, %f, %f]). The PGM is written first and the YAML
// last, both atomically, so a reader never sees a YAML whose image is missing.

#include <filesystem>
#include <string>

#include <opencv2/core.hpp>

#include "semnav/core/error.h"
#include "semnav/messages/occupancy_grid.h"

namespace semnav::io {

enum class MapMode { kTrinary, kScale, kRaw };
const char* MapModeName(MapMode mode);

struct MapServerMetadata {
  std::filesystem::path image;  // resolved against the YAML's folder
  double resolution = 0.05;
  double origin_x = 0.0;
  double origin_y = 0.0;
  double origin_yaw = 0.0;
  bool negate = false;
  double occupied_thresh = 0.65;
  double free_thresh = 0.196;
  MapMode mode = MapMode::kTrinary;
};

struct MapServerMap {
  MapServerMetadata metadata;
  msg::OccupancyGrid grid;  // frame "map", info.origin carries the origin yaw
};

// Parses the YAML only. Errors: "<yaml>:<line>: <field>: <problem>".
Result<MapServerMetadata> ReadMapServerYaml(const std::filesystem::path& yaml_path);
// Loads YAML + image into an OccupancyGrid. Errors name the YAML (and line) or the image file.
Result<MapServerMap> ReadMapServerMap(const std::filesystem::path& yaml_path);
// Converts an image (CV_8UC1/3/4; row 0 = top) with the map_server rules above.
msg::OccupancyGrid OccupancyGridFromImage(const cv::Mat& image, const MapServerMetadata& metadata);

struct MapSaverOptions {
  int free_threshold = 25;      // cells in [0, free_threshold] are written free (254); map_saver --free
  int occupied_threshold = 65;  // cells in [occupied_threshold, 100] are written occupied (0); --occ
  Status Validate() const;
};

// The map_saver PGM image of `grid` (CV_8UC1, row 0 = top).
cv::Mat MapSaverImage(const msg::OccupancyGrid& grid, const MapSaverOptions& options = {});
// Writes <stem>.pgm beside `yaml_path`, then `yaml_path` (image: <stem>.pgm, relative).
Status WriteMapServerMap(const std::filesystem::path& yaml_path, const msg::OccupancyGrid& grid,
                         const MapSaverOptions& options = {});

}  // namespace semnav::io
