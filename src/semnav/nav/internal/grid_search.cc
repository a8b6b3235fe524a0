#include "semnav/nav/internal/grid_search.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <queue>

#include "semnav/nav/planner.h"

namespace semnav::nav::internal {
namespace {

struct QueueEntry {
  double f;
  double g;
  std::uint32_t index;
  // Lowest f first; among equal f the deeper node (larger g) first, which makes A* run straight
  // along a plateau of equal f instead of widening.
  bool operator<(const QueueEntry& other) const { return f != other.f ? f > other.f : g < other.g; }
};

// Octile distance in metres: admissible and consistent for the edge costs of planner.h (each step
// costs at least its length).
double Octile(int dx, int dy, double resolution) {
  const int a = std::abs(dx);
  const int b = std::abs(dy);
  return resolution * (std::max(a, b) + (std::numbers::sqrt2 - 1.0) * std::min(a, b));
}

}  // namespace

SearchResult GridSearch(const Costmap& costmap, std::size_t start, std::optional<std::size_t> goal, bool use_heuristic,
                        double cost_weight) {
  const std::size_t n = costmap.costs().size();
  SearchResult result;
  result.cost.assign(n, std::numeric_limits<double>::infinity());
  result.parent.assign(n, kNoParent);
  std::vector<std::uint8_t> closed(n, 0);
  const std::vector<std::uint8_t>& costs = costmap.costs();
  const int width = costmap.width();
  const int height = costmap.height();
  const double r = costmap.resolution();
  const double diagonal = std::numbers::sqrt2 * r;
  const CellIndex goal_cell = goal ? costmap.CellOf(*goal) : CellIndex{};
  auto heuristic = [&](int x, int y) {
    return use_heuristic && goal ? Octile(x - goal_cell.x, y - goal_cell.y, r) : 0.0;
  };
  auto traversable = [&](int x, int y) {
    return x >= 0 && y >= 0 && x < width && y < height &&
           costs[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)] <
               kInscribedCost;
  };

  std::priority_queue<QueueEntry> open;
  result.cost[start] = 0.0;
  const CellIndex s = costmap.CellOf(start);
  open.push({heuristic(s.x, s.y), 0.0, static_cast<std::uint32_t>(start)});
  static constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
  static constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  while (!open.empty()) {
    const QueueEntry top = open.top();
    open.pop();
    const std::size_t i = top.index;
    if (closed[i] || top.g > result.cost[i]) continue;
    closed[i] = 1;
    ++result.expanded;
    if (goal && i == *goal) {
      result.reached_goal = true;
      break;
    }
    const int x = static_cast<int>(i % static_cast<std::size_t>(width));
    const int y = static_cast<int>(i / static_cast<std::size_t>(width));
    for (int k = 0; k < 8; ++k) {
      const int nx = x + kDx[k];
      const int ny = y + kDy[k];
      if (!traversable(nx, ny)) continue;
      // No corner cutting: a diagonal step needs both cells beside it traversable.
      if (k >= 4 && (!traversable(nx, y) || !traversable(x, ny))) continue;
      const std::size_t j =
          static_cast<std::size_t>(ny) * static_cast<std::size_t>(width) + static_cast<std::size_t>(nx);
      if (closed[j]) continue;
      const double g = top.g + StepCost(k >= 4 ? diagonal : r, costs[i], costs[j], cost_weight);
      if (g < result.cost[j]) {
        result.cost[j] = g;
        result.parent[j] = static_cast<std::int32_t>(i);
        open.push({g + heuristic(nx, ny), g, static_cast<std::uint32_t>(j)});
      }
    }
  }
  return result;
}

std::vector<CellIndex> TracePath(const Costmap& costmap, const SearchResult& result, std::size_t target) {
  std::vector<CellIndex> cells;
  for (std::int32_t i = static_cast<std::int32_t>(target); i != kNoParent;
       i = result.parent[static_cast<std::size_t>(i)]) {
    cells.push_back(costmap.CellOf(static_cast<std::size_t>(i)));
  }
  std::reverse(cells.begin(), cells.end());
  return cells;
}

}  // namespace semnav::nav::internal
