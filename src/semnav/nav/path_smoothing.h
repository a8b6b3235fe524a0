#pragma once

// Line-of-sight shortcutting of a grid path (the "string pulling" post-pass of Theta*-style
// any-angle planners), kept collision-free and no more expensive than the grid path:
// from an anchor, the path jumps to the farthest later waypoint whose straight segment
//  (1) stays on traversable cells (sampled every resolution / 4 against the costmap), and
//  (2) costs no more than the stretch of path it replaces,
// where cost is the continuous version of the planners' edge model (planner.h):
//   C(segment) = integral of (1 + cost_weight * c(p) / 252) ds,
// evaluated with the midpoint rule on resolution / 4 steps. Condition (2) keeps a shortcut from
// cutting through inflated space that the planner had paid to avoid.

#include <Eigen/Core>
#include <vector>

#include "semnav/nav/costmap.h"
#include "semnav/nav/planner.h"

namespace semnav::nav {

struct PathSmoothingOptions {
  bool enabled = true;
  double cost_weight = 1.0;  // must match the planner's, so costs are compared in one model
  Status Validate() const;
};

// Continuous cost of a polyline (see above). +inf if any sample is not traversable.
double ContinuousPathCost(const Costmap& costmap, const std::vector<Eigen::Vector2d>& points, double cost_weight);

// True when every sample of segment a-b lies on a traversable cell.
bool SegmentIsFree(const Costmap& costmap, const Eigen::Vector2d& a, const Eigen::Vector2d& b);

// The shortcut path: `path.poses` replaced by the kept waypoints (start and goal kept), `cost` =
// its continuous cost, `length_m` its length, `cells` emptied. A path of one or two poses is returned
// unchanged (with its continuous cost).
Path SmoothPath(const Costmap& costmap, const Path& path, const PathSmoothingOptions& options);

}  // namespace semnav::nav
