#pragma once

// The one best-first search behind both planners and the cost-to-everything field: Dijkstra when
// the heuristic is off, A* with the octile heuristic when on (graph and edge costs: planner.h).

#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "semnav/nav/costmap.h"

namespace semnav::nav::internal {

inline constexpr std::int32_t kNoParent = -1;

struct SearchResult {
  std::vector<double> cost;            // cost-to-come, +inf where not reached (or not settled by A*)
  std::vector<std::int32_t> parent;    // predecessor cell index, kNoParent for the start / unreached
  bool reached_goal = false;
  std::size_t expanded = 0;
};

// Searches from `start` (a traversable cell index). With `goal`, stops when the goal is settled;
// without, settles every reachable cell (one Dijkstra from the start gives all path costs).
SearchResult GridSearch(const Costmap& costmap, std::size_t start, std::optional<std::size_t> goal, bool use_heuristic,
                        double cost_weight);

// The cell path from the start to `target` through the parents.
std::vector<CellIndex> TracePath(const Costmap& costmap, const SearchResult& result, std::size_t target);

}  // namespace semnav::nav::internal
