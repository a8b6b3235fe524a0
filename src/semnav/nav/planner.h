#pragma once

// Global planners on a Costmap, behind one small interface with a registry by name (Nav2's
// GlobalPlanner plugin habit without ROS): "astar" and "dijkstra".
//
// Both search the same graph, so they return paths of the same cost:
//  * nodes: traversable cells (cost < inscribed, costmap.h); 8-connected; a diagonal step is
//    allowed only when both cells it cuts past are traversable (no corner cutting);
//  * edge cost (metres): l * (1 + cost_weight * (c_a + c_b) / (2 * 252)), l = resolution or
//    sqrt(2) * resolution, c = the two cells' costmap costs. The costmap cost is a traversal penalty
//    on top of the length, symmetric, and never below the length itself, so A*'s octile heuristic
//    h = r * (max(dx, dy) + (sqrt 2 - 1) min(dx, dy)) is admissible and consistent and A* is exact.
//
// Failures are typed: kStartOccupied (the start cell is lethal/inscribed or outside the map),
// kGoalUnreachable (the goal cell is lethal/inscribed or outside the map), kNoPath (both are free but
// not connected).

#include <memory>
#include <string>
#include <vector>

#include "semnav/core/error.h"
#include "semnav/core/pose2.h"
#include "semnav/nav/costmap.h"

namespace semnav::nav {

struct PlannerOptions {
  // Weight of the costmap cost as a traversal penalty (0: shortest path, costs only block).
  double cost_weight = 1.0;

  Status Validate() const;
};

struct Path {
  std::vector<CellIndex> cells;          // the grid path, start cell first (empty after smoothing)
  std::vector<Pose2> poses;              // world poses: start pose, waypoints facing the next one, goal pose
  double cost = 0.0;                     // in the edge-cost model above (m)
  double length_m = 0.0;                 // Euclidean length of the pose polyline
  std::size_t expanded = 0;              // search statistics: cells expanded
};

class Planner {
 public:
  virtual ~Planner() = default;
  virtual std::string name() const = 0;
  // A path from start to goal (positions by the cells that contain them; the first and last poses
  // are `start` and `goal` themselves).
  virtual Result<Path> Plan(const Costmap& costmap, const Pose2& start, const Pose2& goal) const = 0;
};

// "astar" or "dijkstra"; an unknown name is an error listing the known ones.
Result<std::unique_ptr<Planner>> MakePlanner(const std::string& name, const PlannerOptions& options);
std::vector<std::string> PlannerNames();

// Cost (m) of one step between neighbouring cells a and b in the model above.
inline double StepCost(double step_length, std::uint8_t cost_a, std::uint8_t cost_b, double cost_weight) {
  return step_length * (1.0 + cost_weight * (static_cast<double>(cost_a) + static_cast<double>(cost_b)) /
                                   (2.0 * static_cast<double>(kMaxNonObstacleCost)));
}

// Checks start and goal cells (kStartOccupied / kGoalUnreachable with a message naming the point).
Status CheckEndpoints(const Costmap& costmap, const Pose2& start, const Pose2& goal);

// World poses along a cell path: `start`, the centres of the intermediate cells, `goal`; each pose
// faces the next one, the last has the goal's yaw.
std::vector<Pose2> PosesAlong(const Costmap& costmap, const std::vector<CellIndex>& cells, const Pose2& start,
                              const Pose2& goal);
// Poses through world points (first and last replaced by start and goal), facing the next point.
std::vector<Pose2> PosesThrough(const std::vector<Eigen::Vector2d>& points, const Pose2& start, const Pose2& goal);
double PolylineLength(const std::vector<Pose2>& poses);

}  // namespace semnav::nav
