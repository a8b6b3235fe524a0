#pragma once

// The semantic map bundle (seed 001 eq. 4: M_hybrid = M_obj + M_grid), a folder:
//   map.yaml + map.pgm   the occupancy grid, ROS map_server format (io/map_server.h)
//   objects.json         the objects (objects_json.h)
//   semantic_map.png     the picture (semantic_map_render.h), for people; not read back
// Written into a sibling temporary folder and renamed into place, so a failed write leaves nothing.

#include <filesystem>

#include "semnav/core/error.h"
#include "semnav/messages/occupancy_grid.h"
#include "semnav/objects/mapped_object.h"
#include "semnav/objects/semantic_map_render.h"

namespace semnav::objects {

struct SemanticMapBundle {
  msg::OccupancyGrid grid;
  ObjectMapFile objects;
};

// Replaces an existing bundle at `folder` (a folder holding objects.json or map.yaml, or an empty
// one); refuses to replace any other existing path.
Status WriteSemanticMapBundle(const std::filesystem::path& folder, const SemanticMapBundle& bundle,
                              const SemanticMapRenderOptions& render = {});
Result<SemanticMapBundle> ReadSemanticMapBundle(const std::filesystem::path& folder);

}  // namespace semnav::objects
