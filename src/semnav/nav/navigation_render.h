#pragma once

// A picture of a navigation answer, readable at a glance: the occupancy grid (black obstacles,
// white free, grey unknown, north up), every object as a filled box in its class colour (objects/
// class_style.h), door plates with their numbers, the chosen target outlined in red, the path in
// blue, the start (green) and goal (red) with their headings, the command and reason as a caption,
// and a 1 m scale bar.

#include <opencv2/core.hpp>

#include "semnav/nav/navigator.h"
#include "semnav/nav/semantic_map.h"

namespace semnav::nav {

// `result` may be null (the map alone). Image width about `target_width` pixels (whole cells).
cv::Mat RenderNavigation(const SemanticMap& map, const NavigationResult* result, int target_width = 1200);

}  // namespace semnav::nav
