// `semnav demo [--out DIR] [--seed N]`: the main job, end to end on the built-in world. Simulate the
// office, run SLAM on its laser log, project and fuse the simulated detections into an object map,
// save the semantic map bundle, answer spoken-style commands, drive the simulated robot along each
// path, and write DIR/ with the bundle, a PNG per command and report.md. A failed run writes
// nothing: everything is built in a sibling staging folder and renamed into place at the end.

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "command.h"
#include "demo_pipeline.h"
#include "demo_report.h"
#include "semnav/core/atomic_file.h"
#include "semnav/grid/distance_transform.h"
#include "semnav/nav/navigation_render.h"
#include "semnav/nav/rooms_json.h"
#include "semnav/nav/semantic_map.h"
#include "semnav/objects/semantic_map_bundle.h"
#include "semnav/sim/simulator.h"
#include "semnav/sim/world_io.h"

namespace semnav::cli {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

template <typename T>
T OrThrow(Result<T> result) {
  if (!result.ok()) throw SemnavError(result.error());
  return std::move(result).value();
}

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// The commands the demo answers: a unique class, an ambiguous one (nearest by path), a room number,
// relations (on the table, in a room), synonyms.
const std::vector<std::string>& DemoCommands() {
  static const std::vector<std::string> commands = {
      "find a bottle", "go to the chair", "go to room 805", "bring me a cup from the table",
      "the chair in room 803", "go to the television", "find the nearest potted plant"};
  return commands;
}

// Distance from p to an object's footprint rectangle (0 inside).
double DistanceToFootprint(const objects::MappedObject& o, const Eigen::Vector2d& p) {
  const Eigen::Vector2d local = Pose2(o.position.x(), o.position.y(), o.yaw).inverse() * p;
  const double dx = std::max(std::abs(local.x()) - 0.5 * o.size.x(), 0.0);
  const double dy = std::max(std::abs(local.y()) - 0.5 * o.size.y(), 0.0);
  return std::hypot(dx, dy);
}

demo::CommandOutcome AnswerCommand(const std::string& command, int index, const nav::Navigator& navigator,
                                   const Pose2& start, const demo::RunContext& context, const fs::path& out) {
  demo::CommandOutcome outcome;
  outcome.command = command;
  const auto result = navigator.Navigate(command, start);
  if (!result.ok()) {
    outcome.error = result.error().ToString();
    spdlog::warn("  \"{}\": {}", command, outcome.error);
    return outcome;
  }
  outcome.result = *result;
  // The named object's true footprint: the nearest ground-truth object of the chosen class.
  outcome.goal_to_object_m = std::numeric_limits<double>::infinity();
  if (!result->target.is_room) {
    for (const auto& truth : context.ground_truth) {
      if (truth.class_name != result->target.class_name) continue;
      if ((truth.position.head<2>() - result->target.position.head<2>()).norm() > 1.0) continue;
      outcome.goal_to_object_m = std::min(outcome.goal_to_object_m, DistanceToFootprint(truth, result->goal.translation()));
    }
  }
  const CellIndex goal_cell = context.map->WorldToCell(result->goal.translation());
  outcome.goal_clearance_m = context.map->Contains(goal_cell) ? context.distance_to_occupied.at<float>(goal_cell.y, goal_cell.x) : 0.0;
  outcome.drive = demo::DrivePath(*context.world, context.T_world_map, result->path);
  const cv::Mat picture = nav::RenderNavigation(*context.semantic_map, &*result);
  outcome.picture = fmt::format("command_{}.png", index + 1);
  WriteFileAtomically(out / outcome.picture, [&](const fs::path& tmp) -> Status {
    if (!cv::imwrite(tmp.string(), picture)) return MakeError(ErrorCode::kIoError, "cannot write PNG").WithFile(tmp.string());
    return Status::Ok();
  }).ThrowIfError();
  spdlog::info("  \"{}\" -> {} ({}), path {:.1f} m, {}", command, result->target.is_room ? "room " + result->target.room : result->target.id,
               result->target.reason, result->path.length_m, outcome.drive.arrived ? "arrived" : "did NOT arrive");
  return outcome;
}

int RunDemo(const fs::path& out, std::uint64_t seed) {
  const auto total_start = Clock::now();
  const fs::path staging = out.parent_path() / fmt::format(".{}.partial-{}", out.filename().string(), ::getpid());
  if (fs::exists(out) && !fs::is_empty(out) && !fs::exists(out / "report.md")) {
    throw SemnavError(MakeError(ErrorCode::kInvalidArgument, "exists and is not an earlier demo output (no report.md); not replacing it").WithFile(out.string()));
  }
  fs::remove_all(staging);
  struct Cleanup {
    fs::path path;
    ~Cleanup() { std::error_code ec; fs::remove_all(path, ec); }
  } cleanup{staging};
  demo::RunContext context;
  demo::Timings timings;

  spdlog::info("[1/6] simulating the built-in office (seed {})", seed);
  auto start = Clock::now();
  const sim::World world = OrThrow(sim::LoadBuiltinWorld());
  context.world = &world;
  sim::SimulatorOptions sim_options;
  sim_options.seed = seed;
  sim_options.mono = false;
  const auto summary = OrThrow(sim::Simulate(world, std::string(sim::BuiltinWorldYaml()), sim_options, staging / "dataset",
                                             [](double fraction, const sim::SimulationSummary&) {
                                               spdlog::info("  sim: {:.0f} %", 100.0 * fraction);
                                             }));
  timings.simulate = SecondsSince(start);
  const sim::Dataset dataset = OrThrow(sim::LoadDataset(staging / "dataset"));

  spdlog::info("[2/6] SLAM on {} scans", summary.scans);
  start = Clock::now();
  const demo::SlamStage slam = demo::RunSlamStage(dataset);
  context.T_world_map = slam.T_world_map;
  context.map = &slam.map;
  context.distance_to_occupied = grid::DistanceToOccupied(slam.map);
  timings.slam = SecondsSince(start);

  spdlog::info("[3/6] projecting and fusing detections");
  start = Clock::now();
  const demo::MappingStage mapping = demo::RunMappingStage(dataset, world, slam);
  context.ground_truth = demo::GroundTruthInMapFrame(dataset, slam.T_world_map);
  const objects::Evaluation evaluation = objects::EvaluateObjectMap(mapping.objects, context.ground_truth, {});
  timings.mapping = SecondsSince(start);

  spdlog::info("[4/6] writing the semantic map bundle");
  start = Clock::now();
  const fs::path bundle_dir = staging / "out";
  objects::SemanticMapBundle bundle;
  bundle.grid = slam.map.ToMessage();
  bundle.objects.objects = mapping.objects;
  objects::WriteSemanticMapBundle(bundle_dir, bundle).ThrowIfError();
  nav::WriteRoomsJson(bundle_dir / nav::kRoomsFileName, mapping.rooms).ThrowIfError();
  timings.bundle = SecondsSince(start);

  spdlog::info("[5/6] answering {} commands and driving to each goal", DemoCommands().size());
  start = Clock::now();
  const nav::SemanticMap semantic_map = OrThrow(nav::LoadSemanticMap(bundle_dir));
  context.semantic_map = &semantic_map;
  const nav::Navigator navigator = OrThrow(nav::Navigator::Create(semantic_map, nav::NavigatorOptions::ForRobotRadius(world.robot.radius)));
  const Pose2 robot_pose = slam.T_map_base.back();
  std::vector<demo::CommandOutcome> outcomes;
  for (std::size_t i = 0; i < DemoCommands().size(); ++i) {
    outcomes.push_back(AnswerCommand(DemoCommands()[i], static_cast<int>(i), navigator, robot_pose, context, bundle_dir));
  }
  timings.navigate = SecondsSince(start);

  spdlog::info("[6/6] writing the report");
  timings.total = SecondsSince(total_start);
  const std::string report = demo::FormatReport(seed, summary, slam, mapping, evaluation, outcomes, timings,
                                                world.robot.radius);
  WriteFileAtomically(bundle_dir / "report.md", report).ThrowIfError();
  // Move into place: the dataset stays beside the bundle for inspection.
  fs::rename(staging / "dataset", bundle_dir / "dataset");
  if (fs::exists(out)) fs::remove_all(out);
  if (!out.parent_path().empty()) fs::create_directories(out.parent_path());
  fs::rename(bundle_dir, out);
  fmt::print("{}", demo::FormatSummary(slam, evaluation, outcomes, timings, out));
  return demo::AllCommandsSucceeded(outcomes, world.robot.radius) ? kExitOk : kExitBadInput;
}

SEMNAV_COMMAND(CommandSpec{
    "demo", "End to end on the built-in office: simulate, SLAM, detect, fuse, save the bundle, navigate by name",
    [](CLI::App& command) -> std::function<int()> {
      auto out = std::make_shared<std::string>("demo-out");
      auto seed = std::make_shared<std::uint64_t>(1);
      command.add_option("--out", *out, "Output folder (replaced if it holds an earlier demo)")->capture_default_str();
      command.add_option("--seed", *seed, "Simulation seed")->capture_default_str();
      return [out, seed] { return RunDemo(fs::absolute(*out), *seed); };
    }});

}  // namespace
}  // namespace semnav::cli
