#include "semnav/nav/navigator.h"

#include <chrono>

#include "semnav/nav/cost_field.h"

namespace semnav::nav {
namespace {

double MsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

NavigatorOptions NavigatorOptions::ForRobotRadius(double radius) {
  NavigatorOptions options;
  options.costmap.inscribed_radius = radius;
  options.costmap.inflation_radius = std::max(options.costmap.inflation_radius, radius);
  options.resolver.goal.safety_distance = radius;
  return options;
}

Status NavigatorOptions::Validate() const {
  if (Status s = costmap.Validate(); !s.ok()) return s;
  if (Status s = planner_options.Validate(); !s.ok()) return s;
  if (Status s = smoothing.Validate(); !s.ok()) return s;
  return resolver.Validate();
}

Navigator::Navigator(const SemanticMap& map, const NavigatorOptions& options, std::unique_ptr<Planner> planner)
    : map_(&map),
      options_(options),
      costmap_(std::make_shared<Costmap>(map.grid, options.costmap)),
      planner_(std::move(planner)) {
  options_.smoothing.cost_weight = options_.planner_options.cost_weight;
}

Result<Navigator> Navigator::Create(const SemanticMap& map, const NavigatorOptions& options) {
  if (Status s = options.Validate(); !s.ok()) return s.error();
  auto planner = MakePlanner(options.planner, options.planner_options);
  if (!planner.ok()) return planner.error();
  return Navigator(map, options, std::move(planner).value());
}

Result<NavigationResult> Navigator::Navigate(const std::string& command, const Pose2& start) const {
  const auto t0 = std::chrono::steady_clock::now();
  NavigationResult result;
  result.command = command;
  result.start = start;
  auto parsed = ParseCommand(command);
  if (!parsed.ok()) {
    Error e = parsed.error();
    if (e.code == ErrorCode::kNotFound) e.message += "; the map holds: " + DescribeClasses(map_->objects);
    return e;
  }
  result.parsed = *parsed;
  auto field = CostField::Compute(*costmap_, start, options_.planner_options);
  if (!field.ok()) return field.error();
  auto target = ResolveTarget(result.parsed, *map_, *costmap_, *field, options_.resolver);
  if (!target.ok()) return target.error();
  result.target = *target;
  result.goal = target->goal.pose;
  const auto t_plan = std::chrono::steady_clock::now();
  auto raw = planner_->Plan(*costmap_, start, result.goal);
  if (!raw.ok()) return raw.error();
  result.raw_path = *raw;
  result.path = SmoothPath(*costmap_, result.raw_path, options_.smoothing);
  result.planning_ms = MsSince(t_plan);
  result.total_ms = MsSince(t0);
  return result;
}

nlohmann::json NavigationToJson(const NavigationResult& r) {
  nlohmann::json path = nlohmann::json::array();
  for (const Pose2& p : r.path.poses) path.push_back({p.x(), p.y()});
  nlohmann::json target = {{"id", r.target.is_room ? "room " + r.target.room : r.target.id},
                           {"class", r.target.class_name},
                           {"position", {r.target.position.x(), r.target.position.y(), r.target.position.z()}}};
  if (r.target.is_room) target["room"] = r.target.room;
  return {{"command", r.command},
          {"target", target},
          {"goal", {r.goal.x(), r.goal.y(), r.goal.theta()}},
          {"path", path},
          {"length_m", r.path.length_m},
          {"reason", r.target.reason},
          {"raw_length_m", r.raw_path.length_m},
          {"cost", r.path.cost},
          {"raw_cost", r.raw_path.cost},
          {"planning_ms", r.planning_ms}};
}

}  // namespace semnav::nav
