#include "semnav/nav/goal_search.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace semnav::nav {
namespace {

struct Context {
  const Costmap& costmap;
  const Eigen::Vector2d& center;
  const GoalSearchOptions& options;
  const std::function<bool(const CellIndex&)>& accept;
  double object_radius;

  bool Acceptable(const CellIndex& c) const {
    return costmap.IsKnownFree(c) && costmap.IsTraversable(c) &&
           costmap.DistanceToObstacle(c) >= options.safety_distance - 1e-9 && (!accept || accept(c));
  }
  GoalCandidate Make(const CellIndex& c, std::string method) const {
    const Eigen::Vector2d p = costmap.CellCenter(c);
    const Eigen::Vector2d to_object = center - p;
    return {Pose2(p, std::atan2(to_object.y(), to_object.x())), c, to_object.norm(), std::move(method)};
  }
};

// Walks one axis; nullopt when it is blocked or leaves the search distance.
std::optional<GoalCandidate> SearchAxis(const Context& ctx, const Eigen::Vector2d& direction, const char* name) {
  const double step = ctx.options.step > 0.0 ? ctx.options.step : ctx.costmap.resolution();
  bool left_the_object = false;
  CellIndex previous{-1 << 30, -1 << 30};
  for (int k = 0; k * step <= ctx.options.max_axis_distance; ++k) {
    const CellIndex c = ctx.costmap.WorldToCell(ctx.center + (k * step) * direction);
    if (!ctx.costmap.Contains(c)) return std::nullopt;
    if (c == previous) continue;
    previous = c;
    const bool free = ctx.costmap.IsKnownFree(c);
    if (free) left_the_object = true;
    else if (left_the_object) return std::nullopt;  // an obstacle after free space: a wall in between
    if (ctx.Acceptable(c)) return ctx.Make(c, name);
  }
  return std::nullopt;
}

// Walking from cell c to the object's centre, the first obstacle met is the object itself.
bool SeesObject(const Context& ctx, const CellIndex& c) {
  const Eigen::Vector2d from = ctx.costmap.CellCenter(c);
  const double length = (ctx.center - from).norm();
  const double step = 0.5 * ctx.costmap.resolution();
  const double reach = ctx.object_radius + 1.5 * ctx.costmap.resolution();
  for (double s = 0.0; s < length; s += step) {
    const Eigen::Vector2d p = from + (ctx.center - from) * (s / length);
    if (!ctx.costmap.IsKnownFree(ctx.costmap.WorldToCell(p))) return (p - ctx.center).norm() <= reach;
  }
  return true;
}

std::vector<GoalCandidate> RingSearch(const Context& ctx) {
  const double radius = ctx.options.max_ring_radius;
  const CellIndex lo = ctx.costmap.WorldToCell(ctx.center - Eigen::Vector2d(radius, radius));
  const CellIndex hi = ctx.costmap.WorldToCell(ctx.center + Eigen::Vector2d(radius, radius));
  std::vector<GoalCandidate> found;
  for (int y = std::max(lo.y, 0); y <= std::min(hi.y, ctx.costmap.height() - 1); ++y) {
    for (int x = std::max(lo.x, 0); x <= std::min(hi.x, ctx.costmap.width() - 1); ++x) {
      const CellIndex c{x, y};
      if ((ctx.costmap.CellCenter(c) - ctx.center).norm() > radius || !ctx.Acceptable(c) || !SeesObject(ctx, c)) {
        continue;
      }
      found.push_back(ctx.Make(c, "ring"));
    }
  }
  return found;
}

}  // namespace

Status GoalSearchOptions::Validate() const {
  auto invalid = [](const char* field, const char* why) {
    return MakeError(ErrorCode::kInvalidArgument, why).WithField(field);
  };
  if (!(safety_distance >= 0.0) || !std::isfinite(safety_distance)) return invalid("safety_distance", "must be >= 0");
  if (!(step >= 0.0) || !std::isfinite(step)) return invalid("step", "must be >= 0");
  if (!(max_axis_distance > 0.0) || !std::isfinite(max_axis_distance)) {
    return invalid("max_axis_distance", "must be > 0");
  }
  if (!(max_ring_radius >= 0.0) || !std::isfinite(max_ring_radius)) return invalid("max_ring_radius", "must be >= 0");
  return Status::Ok();
}

Result<std::vector<GoalCandidate>> FindGoalCandidates(const Costmap& costmap, const Eigen::Vector2d& object_center,
                                                      double object_yaw, const GoalSearchOptions& options,
                                                      const std::function<bool(const CellIndex&)>& accept,
                                                      double object_radius) {
  if (Status s = options.Validate(); !s.ok()) return s.error();
  const Context ctx{costmap, object_center, options, accept, object_radius};
  const Eigen::Vector2d ex(std::cos(object_yaw), std::sin(object_yaw));
  const Eigen::Vector2d ey(-ex.y(), ex.x());
  std::vector<GoalCandidate> candidates;
  const std::pair<Eigen::Vector2d, const char*> axes[4] = {
      {ex, "axis +e_x"}, {-ex, "axis -e_x"}, {ey, "axis +e_y"}, {-ey, "axis -e_y"}};
  for (const auto& [direction, name] : axes) {
    if (auto candidate = SearchAxis(ctx, direction, name)) candidates.push_back(*candidate);
  }
  if (candidates.empty()) candidates = RingSearch(ctx);
  if (candidates.empty()) {
    return MakeError(ErrorCode::kGoalUnreachable,
                     fmt::format("no reachable free cell at least {:.2f} m from obstacles near ({:.2f}, {:.2f}): the "
                                 "object's four axes are blocked within {:.2f} m and the ring search within {:.2f} m "
                                 "found none",
                                 options.safety_distance, object_center.x(), object_center.y(),
                                 options.max_axis_distance, options.max_ring_radius));
  }
  std::stable_sort(candidates.begin(), candidates.end(), [](const GoalCandidate& a, const GoalCandidate& b) {
    return a.distance_to_object < b.distance_to_object;
  });
  return candidates;
}

Result<GoalCandidate> FindGoal(const Costmap& costmap, const Eigen::Vector2d& object_center, double object_yaw,
                               const GoalSearchOptions& options, const std::function<bool(const CellIndex&)>& accept,
                               double object_radius) {
  auto candidates = FindGoalCandidates(costmap, object_center, object_yaw, options, accept, object_radius);
  if (!candidates.ok()) return candidates.error();
  return candidates->front();
}

}  // namespace semnav::nav
