// `semnav navigate BUNDLE --from X,Y[,YAW] --command "find a bottle" [--out path.png] [--json FILE]`:
// answers one plain-English command on a semantic map bundle (map.yaml + map.pgm + objects.json
// [+ rooms.json]): which object, a safe reachable goal next to it (seed 001 §D) and a path there.

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <cmath>
#include <sstream>

#include "command.h"
#include "semnav/core/atomic_file.h"
#include "semnav/io/png.h"
#include "semnav/nav/navigation_render.h"
#include "semnav/nav/navigator.h"

namespace semnav::cli {
namespace {

struct NavigateArgs {
  std::string bundle;
  std::string from;
  std::string command;
  std::string out_png;
  std::string out_json;
  std::string planner = "astar";
  std::string unknown = "lethal";
  double robot_radius = 0.2;
  double inflation_radius = 0.55;
  double cost_scaling_factor = 10.0;
  bool no_smoothing = false;
};

// "X,Y" or "X,Y,YAW" (yaw in radians) of finite numbers; nullopt when malformed.
std::optional<Pose2> ParsePose(const std::string& text) {
  std::vector<double> v;
  std::stringstream in(text);
  for (std::string part; std::getline(in, part, ',');) {
    try {
      std::size_t used = 0;
      v.push_back(std::stod(part, &used));
      if (used != part.size() || !std::isfinite(v.back())) return std::nullopt;
    } catch (const std::exception&) {
      return std::nullopt;
    }
  }
  if (v.size() != 2 && v.size() != 3) return std::nullopt;
  return Pose2(v[0], v[1], v.size() == 3 ? v[2] : 0.0);
}

int Run(const NavigateArgs& args) {
  const std::optional<Pose2> start = ParsePose(args.from);
  if (!start) {
    fmt::print(stderr, "semnav: navigate: --from: expected X,Y or X,Y,YAW (finite numbers: metres, radians), got '{}'\n", args.from);
    return kExitUsage;
  }
  nav::NavigatorOptions options = nav::NavigatorOptions::ForRobotRadius(args.robot_radius);
  options.planner = args.planner;
  options.costmap.inflation_radius = std::max(args.inflation_radius, args.robot_radius);
  options.costmap.cost_scaling_factor = args.cost_scaling_factor;
  options.costmap.unknown_policy = args.unknown == "cost" ? nav::UnknownSpacePolicy::kCost : nav::UnknownSpacePolicy::kLethal;
  options.smoothing.enabled = !args.no_smoothing;
  const nav::SemanticMap map = nav::LoadSemanticMap(args.bundle).ValueOrThrow();
  const nav::Navigator navigator = nav::Navigator::Create(map, options).ValueOrThrow();
  spdlog::debug("navigate: {} objects, {} door plates, {} x {} cells", map.objects.size(), map.door_plates.size(),
                map.grid.width(), map.grid.height());
  const nav::NavigationResult result = navigator.Navigate(args.command, *start).ValueOrThrow();
  // Outputs only once everything has succeeded: a failed command writes nothing.
  if (!args.out_json.empty()) {
    WriteFileAtomically(args.out_json, nav::NavigationToJson(result).dump(2) + "\n").ThrowIfError();
  }
  if (!args.out_png.empty()) {
    const cv::Mat image = nav::RenderNavigation(map, &result);
    io::WritePng(args.out_png, image).ThrowIfError();
  }
  fmt::print("command: {}\ntarget: {}\ngoal: [{:.2f}, {:.2f}, {:.3f}]\npath: {} poses, {:.2f} m (grid path {:.2f} m), "
             "planned in {:.1f} ms\n",
             args.command, result.target.reason, result.goal.x(), result.goal.y(), result.goal.theta(),
             result.path.poses.size(), result.path.length_m, result.raw_path.length_m, result.planning_ms);
  return kExitOk;
}

SEMNAV_COMMAND(CommandSpec{
    "navigate", "Answer a plain-English command (\"find a bottle\", \"go to room 805\") with a goal and a path",
    [](CLI::App& command) -> std::function<int()> {
      auto args = std::make_shared<NavigateArgs>();
      command.add_option("BUNDLE", args->bundle, "Semantic map bundle folder (map.yaml, objects.json[, rooms.json])")
          ->required();
      command.add_option("--from", args->from, "Robot pose X,Y[,YAW] in the map frame (m, rad)")->required();
      command.add_option("--command", args->command, "What to do, e.g. \"find a bottle\"")->required();
      command.add_option("--out", args->out_png, "Write a PNG of the map, objects, path, start and goal");
      command.add_option("--json", args->out_json, "Write the answer as JSON");
      command.add_option("--planner", args->planner, "Planner: astar | dijkstra")->capture_default_str();
      command.add_option("--robot-radius", args->robot_radius, "Robot radius = psi, the goal's safety distance (m)")
          ->capture_default_str()
          ->check(CLI::PositiveNumber);
      command.add_option("--inflation-radius", args->inflation_radius, "Costmap inflation radius (m)")
          ->capture_default_str();
      command.add_option("--cost-scaling-factor", args->cost_scaling_factor, "Nav2 inflation decay (1/m)")
          ->capture_default_str();
      command.add_option("--unknown", args->unknown, "Unknown space: lethal | cost")
          ->capture_default_str()
          ->check(CLI::IsMember({"lethal", "cost"}));
      command.add_flag("--no-smoothing", args->no_smoothing, "Keep the raw grid path");
      return [args] { return Run(*args); };
    }});

}  // namespace
}  // namespace semnav::cli
