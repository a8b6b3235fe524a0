#pragma once

// The navigation pipeline for one command: parse -> one Dijkstra from the robot (path costs to
// everything) -> resolve the target and its seed 001 §D goal -> plan (registered planner) -> smooth.

#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "semnav/core/error.h"
#include "semnav/core/pose2.h"
#include "semnav/nav/command_parser.h"
#include "semnav/nav/costmap.h"
#include "semnav/nav/path_smoothing.h"
#include "semnav/nav/planner.h"
#include "semnav/nav/semantic_map.h"
#include "semnav/nav/target_resolver.h"

namespace semnav::nav {

struct NavigatorOptions {
  CostmapOptions costmap;              // inscribed_radius = the robot radius
  std::string planner = "astar";       // planner.h registry name
  PlannerOptions planner_options;
  PathSmoothingOptions smoothing;      // its cost_weight is set to the planner's
  TargetResolverOptions resolver;      // resolver.goal.safety_distance = psi

  // Options for a robot of radius r: inscribed radius and psi both r.
  static NavigatorOptions ForRobotRadius(double radius);
  Status Validate() const;
};

struct NavigationResult {
  std::string command;
  ParsedCommand parsed;
  ResolvedTarget target;
  Pose2 start;
  Pose2 goal;
  Path raw_path;      // the planner's grid path
  Path path;          // smoothed (= raw when smoothing is off)
  double planning_ms = 0.0;  // planner + smoothing
  double total_ms = 0.0;     // parse + cost field + resolution + planning
};

class Navigator {
 public:
  // Builds the costmap of `map` (kept by reference: it must outlive the navigator).
  static Result<Navigator> Create(const SemanticMap& map, const NavigatorOptions& options);

  Result<NavigationResult> Navigate(const std::string& command, const Pose2& start) const;

  const Costmap& costmap() const { return *costmap_; }
  const SemanticMap& map() const { return *map_; }
  const NavigatorOptions& options() const { return options_; }

 private:
  Navigator(const SemanticMap& map, const NavigatorOptions& options, std::unique_ptr<Planner> planner);
  const SemanticMap* map_;
  NavigatorOptions options_;
  std::shared_ptr<const Costmap> costmap_;
  std::shared_ptr<const Planner> planner_;
};

// {"command", "target": {"id", "class", "position"}, "goal": [x, y, yaw], "path": [[x, y], ...],
//  "length_m", "reason"} plus "raw_length_m", "cost", "raw_cost", "planning_ms".
nlohmann::json NavigationToJson(const NavigationResult& result);

}  // namespace semnav::nav
