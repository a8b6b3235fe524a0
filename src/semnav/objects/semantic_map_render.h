#pragma once

// semantic_map.png, drawn like seed 000 fig. 5: obstacles black, free space white, unexplored grey,
// every object a filled closed shape (its oriented footprint) in its class colour (class_style.h),
// plus a legend (class names with counts) and a scale bar.

#include <opencv2/core.hpp>
#include <vector>

#include "semnav/messages/occupancy_grid.h"
#include "semnav/objects/mapped_object.h"

namespace semnav::objects {

struct SemanticMapRenderOptions {
  // Pixels per grid cell: chosen so the map's longer side is about target_size px (at least 1).
  int target_size = 1000;
  int occupied_threshold = 65;  // cell values >= this are drawn black
  int free_threshold = 25;      // cell values in [0, this] white; the rest grey
  double min_footprint_px = 8;  // small objects (cups) stay visible
  std::string Validate() const;
};

// The map as a BGR image. An empty grid gives a grey canvas around the objects.
cv::Mat RenderSemanticMap(const msg::OccupancyGrid& grid, const std::vector<MappedObject>& objects,
                          const SemanticMapRenderOptions& options = {});

}  // namespace semnav::objects
