#pragma once

// Cost of the best path from one start to every cell (one Dijkstra run, the same graph and edge
// costs as the planners, planner.h). Target resolution ranks candidate goals by it: the nearest
// object is the one with the cheapest path, not the smallest straight-line distance.

#include <cmath>
#include <limits>
#include <vector>

#include "semnav/core/error.h"
#include "semnav/core/pose2.h"
#include "semnav/nav/costmap.h"
#include "semnav/nav/internal/grid_search.h"
#include "semnav/nav/planner.h"

namespace semnav::nav {

class CostField {
 public:
  // Fails with kStartOccupied when the start cell is not traversable.
  static Result<CostField> Compute(const Costmap& costmap, const Pose2& start, const PlannerOptions& options);

  bool Reachable(const CellIndex& c) const { return costmap_->Contains(c) && std::isfinite(Cost(c)); }
  // Path cost (m, edge-cost model of planner.h); +inf when unreachable.
  double Cost(const CellIndex& c) const {
    return costmap_->Contains(c) ? search_.cost[costmap_->Index(c)] : std::numeric_limits<double>::infinity();
  }
  // The optimal path to a reachable cell as poses (from the start pose to `goal`).
  Path PathTo(const Pose2& goal) const;
  const Pose2& start() const { return start_; }

 private:
  CostField(const Costmap& costmap, const Pose2& start, internal::SearchResult search)
      : costmap_(&costmap), start_(start), search_(std::move(search)) {}
  const Costmap* costmap_;
  Pose2 start_;
  internal::SearchResult search_;
};

}  // namespace semnav::nav
