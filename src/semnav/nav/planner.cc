#include "semnav/nav/planner.h"

#include <fmt/format.h>

#include <cmath>

#include "semnav/nav/internal/grid_search.h"

namespace semnav::nav {

Status PlannerOptions::Validate() const {
  if (!(cost_weight >= 0.0) || !std::isfinite(cost_weight)) {
    return MakeError(ErrorCode::kInvalidArgument, "must be >= 0").WithField("cost_weight");
  }
  return Status::Ok();
}

namespace {

std::string Where(const Eigen::Vector2d& p) { return fmt::format("({:.2f}, {:.2f})", p.x(), p.y()); }

std::string WhyBlocked(const Costmap& costmap, const CellIndex& cell) {
  if (!costmap.Contains(cell)) return "is outside the map";
  if (costmap.IsUnknown(cell) && costmap.options().unknown_policy == UnknownSpacePolicy::kLethal) {
    return "is in unknown space";
  }
  if (costmap.Cost(cell) == kLethalCost) return "is on an obstacle";
  return fmt::format("is {:.2f} m from an obstacle, closer than the robot radius {:.2f} m",
                     costmap.DistanceToObstacle(cell), costmap.options().inscribed_radius);
}

// A* and Dijkstra differ only in the heuristic: one class, two registered names.
class GridPlanner final : public Planner {
 public:
  GridPlanner(std::string name, bool use_heuristic, const PlannerOptions& options)
      : name_(std::move(name)), use_heuristic_(use_heuristic), options_(options) {}
  std::string name() const override { return name_; }

  Result<Path> Plan(const Costmap& costmap, const Pose2& start, const Pose2& goal) const override {
    if (Status s = CheckEndpoints(costmap, start, goal); !s.ok()) return s.error();
    const std::size_t s_index = costmap.Index(costmap.WorldToCell(start.translation()));
    const std::size_t g_index = costmap.Index(costmap.WorldToCell(goal.translation()));
    const internal::SearchResult search =
        internal::GridSearch(costmap, s_index, g_index, use_heuristic_, options_.cost_weight);
    if (!search.reached_goal) {
      return MakeError(ErrorCode::kNoPath,
                       fmt::format("no path from {} to {}: the goal is not connected to the start through free space "
                                   "(searched {} cells)",
                                   Where(start.translation()), Where(goal.translation()), search.expanded));
    }
    Path path;
    path.cells = internal::TracePath(costmap, search, g_index);
    path.poses = PosesAlong(costmap, path.cells, start, goal);
    path.cost = search.cost[g_index];
    path.length_m = PolylineLength(path.poses);
    path.expanded = search.expanded;
    return path;
  }

 private:
  std::string name_;
  bool use_heuristic_;
  PlannerOptions options_;
};

}  // namespace

Status CheckEndpoints(const Costmap& costmap, const Pose2& start, const Pose2& goal) {
  const CellIndex s = costmap.WorldToCell(start.translation());
  if (!costmap.IsTraversable(s)) {
    return MakeError(ErrorCode::kStartOccupied,
                     fmt::format("start {} {}", Where(start.translation()), WhyBlocked(costmap, s)));
  }
  const CellIndex g = costmap.WorldToCell(goal.translation());
  if (!costmap.IsTraversable(g)) {
    return MakeError(ErrorCode::kGoalUnreachable,
                     fmt::format("goal {} is occupied: it {}", Where(goal.translation()), WhyBlocked(costmap, g)));
  }
  return Status::Ok();
}

Result<std::unique_ptr<Planner>> MakePlanner(const std::string& name, const PlannerOptions& options) {
  if (Status s = options.Validate(); !s.ok()) return s.error();
  if (name == "astar") return std::unique_ptr<Planner>(std::make_unique<GridPlanner>(name, true, options));
  if (name == "dijkstra") return std::unique_ptr<Planner>(std::make_unique<GridPlanner>(name, false, options));
  return MakeError(ErrorCode::kNotFound,
                   fmt::format("unknown planner '{}' (known: {})", name, fmt::join(PlannerNames(), ", ")))
      .WithField("planner");
}

std::vector<std::string> PlannerNames() { return {"astar", "dijkstra"}; }

std::vector<Pose2> PosesThrough(const std::vector<Eigen::Vector2d>& points, const Pose2& start, const Pose2& goal) {
  std::vector<Eigen::Vector2d> p = points;
  if (p.empty()) p = {start.translation(), goal.translation()};
  p.front() = start.translation();
  if (p.size() == 1) p.push_back(goal.translation());
  p.back() = goal.translation();
  std::vector<Pose2> poses;
  poses.reserve(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    double yaw = goal.theta();
    if (i == 0) yaw = start.theta();
    else if (i + 1 < p.size()) yaw = std::atan2(p[i + 1].y() - p[i].y(), p[i + 1].x() - p[i].x());
    poses.emplace_back(p[i], yaw);
  }
  return poses;
}

std::vector<Pose2> PosesAlong(const Costmap& costmap, const std::vector<CellIndex>& cells, const Pose2& start,
                              const Pose2& goal) {
  std::vector<Eigen::Vector2d> points;
  points.reserve(cells.size());
  for (const CellIndex& c : cells) points.push_back(costmap.CellCenter(c));
  return PosesThrough(points, start, goal);
}

double PolylineLength(const std::vector<Pose2>& poses) {
  double length = 0.0;
  for (std::size_t i = 1; i < poses.size(); ++i) length += (poses[i].translation() - poses[i - 1].translation()).norm();
  return length;
}

}  // namespace semnav::nav
