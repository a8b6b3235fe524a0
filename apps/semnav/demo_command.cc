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

#include "command.h"
#include "demo_pipeline.h"
#include "demo_report.h"
#include "semnav/core/atomic_file.h"
#include "semnav/core/polygon.h"
#include "semnav/grid/distance_transform.h"
#include "semnav/io/png.h"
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

// The commands the demo answers: ambiguous classes (resolved by path length: bottle, chair), a room
// without a read door plate (805: its outline) and one with a fused plate whose misreads were rejected
// (807), relations ("on the table", "in room 803"), synonyms (television -> tv, sofa -> couch).
const std::vector<std::string>& DemoCommands() {
  static const std::vector<std::string> commands = {
      "find a bottle", "go to the chair", "go to room 805", "go to room 807", "bring me the cup on the table",
      "the chair in room 803", "go to the television", "find the nearest potted plant", "go to the sofa"};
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
  // The named object's true footprint: the nearest ground-truth object of the chosen class within 1 m
  // of the mapped one (a false positive has none: infinite distance, a failed command). A room: its
  // true outline. Measured from the goal and, after driving, from where the robot really ended.
  outcome.drive = demo::DrivePath(context.drive, context.true_start, context.estimated_start, result->path,
                                  static_cast<std::uint64_t>(index + 1));
  const Eigen::Vector2d end = context.T_world_map.inverse() * outcome.drive.final_truth.translation();
  outcome.goal_to_object_m = outcome.end_to_object_m = std::numeric_limits<double>::infinity();
  if (result->target.is_room) {
    for (const sim::Room& room : context.world->rooms) {
      if (room.number != result->target.room) continue;
      std::vector<Eigen::Vector2d> outline;
      for (const auto& p : room.polygon) outline.push_back(context.T_world_map.inverse() * p);
      outcome.goal_to_object_m = DistanceToPolygon(outline, result->goal.translation());
      outcome.end_to_object_m = DistanceToPolygon(outline, end);
    }
  } else {
    for (const auto& truth : context.ground_truth) {
      if (truth.class_name != result->target.class_name) continue;
      if ((truth.position.head<2>() - result->target.position.head<2>()).norm() > 1.0) continue;
      outcome.goal_to_object_m =
          std::min(outcome.goal_to_object_m, DistanceToFootprint(truth, result->goal.translation()));
      outcome.end_to_object_m = std::min(outcome.end_to_object_m, DistanceToFootprint(truth, end));
    }
  }
  const CellIndex goal_cell = context.map->WorldToCell(result->goal.translation());
  outcome.goal_clearance_m =
      context.map->Contains(goal_cell) ? context.distance_to_occupied.at<float>(goal_cell.y, goal_cell.x) : 0.0;
  const cv::Mat picture = nav::RenderNavigation(*context.semantic_map, &*result);
  outcome.picture = fmt::format("command_{}.png", index + 1);
  io::WritePng(out / outcome.picture, picture).ThrowIfError();
  spdlog::info("  \"{}\" -> {}, path {:.1f} m, {}; goal {:.2f} m from it, robot ended {:.2f} m from it", command,
               result->target.is_room ? "room " + result->target.room : result->target.id, result->path.length_m,
               outcome.drive.arrived ? "arrived" : "did NOT arrive", outcome.goal_to_object_m, outcome.end_to_object_m);
  return outcome;
}

struct DemoArgs {
  std::string out = "demo-out";
  std::uint64_t seed = 1;
  bool keep_dataset = false;
};

// The built-in office along its whole route, RGB-D only, in the light mode (no colour, depth only
// where there are detections): what projection needs, at a fraction of a full run's cost.
sim::SimulationSummary SimulateStage(const sim::World& world, std::uint64_t seed, const fs::path& dataset_dir) {
  sim::SimulatorOptions options;
  options.seed = seed;
  options.mono = false;
  options.write_rgb = false;
  options.depth_only_with_detections = true;
  int last_percent = 0;
  const auto progress = [&](double fraction, const sim::SimulationSummary& s) {
    const int percent = static_cast<int>(100.0 * fraction);
    if (percent < last_percent + 20) return;
    last_percent = percent;
    spdlog::info("  sim: {:3d} % of the route, {} scans, {} RGB-D frames", percent, s.scans, s.rgbd_frames);
  };
  return OrThrow(sim::Simulate(world, std::string(sim::BuiltinWorldYaml()), options, dataset_dir, progress));
}

std::vector<demo::CommandOutcome> CommandStage(const demo::RunContext& context, const Pose2& start,
                                               const fs::path& out) {
  const nav::Navigator navigator = OrThrow(nav::Navigator::Create(
      *context.semantic_map, nav::NavigatorOptions::ForRobotRadius(context.world->robot.radius)));
  std::vector<demo::CommandOutcome> outcomes;
  for (std::size_t i = 0; i < DemoCommands().size(); ++i) {
    outcomes.push_back(AnswerCommand(DemoCommands()[i], static_cast<int>(i), navigator, start, context, out));
  }
  return outcomes;
}

// Everything is built in a sibling folder of `out` (same file system, so the final rename is atomic);
// the folder is removed unless its result was moved into place.
struct StagingFolder {
  explicit StagingFolder(const fs::path& out)
      : path(out.parent_path() / fmt::format(".{}.partial-{}", out.filename().string(), ::getpid())) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  StagingFolder(const StagingFolder&) = delete;
  StagingFolder& operator=(const StagingFolder&) = delete;
  ~StagingFolder() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  // Renames the finished bundle to `out`: an earlier demo output there is replaced only now.
  void MoveIntoPlace(const fs::path& bundle_dir, const fs::path& out, bool keep_dataset) const {
    if (keep_dataset) fs::rename(path / "dataset", bundle_dir / "dataset");
    if (fs::exists(out)) fs::remove_all(out);
    fs::rename(bundle_dir, out);
  }

  fs::path path;
};

// The demo replaces only an earlier demo output (or an empty folder), never anything else.
void RefuseToReplaceOtherFiles(const fs::path& out) {
  if (fs::exists(out) && (!fs::is_directory(out) || (!fs::is_empty(out) && !fs::exists(out / "report.md")))) {
    throw SemnavError(MakeError(ErrorCode::kInvalidArgument,
                                "exists and is not an earlier demo output (no report.md): not replacing it")
                          .WithFile(out.string()));
  }
}

void WriteBundleStage(const fs::path& bundle_dir, const demo::SlamStage& slam, const demo::MappingStage& mapping) {
  objects::SemanticMapBundle bundle;
  bundle.grid = slam.map.ToMessage();
  bundle.objects.objects = mapping.objects;
  objects::WriteSemanticMapBundle(bundle_dir, bundle).ThrowIfError();
  nav::WriteRoomsJson(bundle_dir / nav::kRoomsFileName, mapping.rooms).ThrowIfError();
}

void WriteReports(const fs::path& bundle_dir, std::uint64_t seed, const sim::SimulationSummary& summary,
                  const demo::SlamStage& slam, const demo::MappingStage& mapping, const objects::Evaluation& evaluation,
                  const std::vector<demo::CommandOutcome>& outcomes, const demo::Timings& timings,
                  double robot_radius) {
  WriteFileAtomically(bundle_dir / "report.md",
                      demo::FormatReport(seed, summary, slam, mapping, evaluation, outcomes, timings, robot_radius))
      .ThrowIfError();
  WriteFileAtomically(bundle_dir / "report.json",
                      demo::FormatReportJson(seed, summary, slam, mapping, evaluation, outcomes, timings, robot_radius))
      .ThrowIfError();
}

int RunDemo(const DemoArgs& args) {
  const auto total_start = Clock::now();
  const fs::path out = fs::absolute(args.out);
  RefuseToReplaceOtherFiles(out);
  const StagingFolder staging(out);
  const fs::path bundle_dir = staging.path / "out";
  demo::RunContext context;
  demo::Timings timings;

  spdlog::info("[1/6] simulating the built-in office (seed {})", args.seed);
  auto start = Clock::now();
  const sim::World world = OrThrow(sim::LoadBuiltinWorld());
  context.world = &world;
  const sim::SimulationSummary summary = SimulateStage(world, args.seed, staging.path / "dataset");
  const sim::Dataset dataset = OrThrow(sim::LoadDataset(staging.path / "dataset"));
  timings.simulate = SecondsSince(start);

  spdlog::info("[2/6] SLAM (default mode) on {} scans", summary.scans);
  start = Clock::now();
  const demo::SlamStage slam = demo::RunSlamStage(dataset);
  context.T_world_map = slam.T_world_map;
  context.map = &slam.map;
  context.distance_to_occupied = grid::DistanceToOccupied(slam.map);
  const sim::Scene scene(world);
  const slam::LikelihoodField field = slam::LikelihoodField::FromOccupancyGrid(slam.map, {});
  context.drive = {&world, &scene, &field, slam.T_world_map};
  context.true_start = slam.final_truth;
  context.estimated_start = slam.T_map_base.back();
  timings.slam = SecondsSince(start);

  spdlog::info("[3/6] projecting {} RGB-D frames with SLAM poses and fusing", summary.rgbd_frames);
  start = Clock::now();
  const demo::MappingStage mapping = demo::RunMappingStage(dataset, world, slam);
  context.ground_truth = demo::GroundTruthInMapFrame(dataset, slam.T_world_map);
  const objects::Evaluation evaluation = objects::EvaluateObjectMap(mapping.objects, context.ground_truth, {});
  timings.mapping = SecondsSince(start);

  spdlog::info("[4/6] writing the semantic map bundle ({} objects, {} door plates)", mapping.objects.size(),
               mapping.rooms.door_plates.size());
  start = Clock::now();
  WriteBundleStage(bundle_dir, slam, mapping);
  timings.bundle = SecondsSince(start);

  spdlog::info("[5/6] answering {} commands from the robot's final pose and driving each path", DemoCommands().size());
  start = Clock::now();
  // Navigation reads the bundle back the way `semnav navigate` does.
  const nav::SemanticMap semantic_map = OrThrow(nav::LoadSemanticMap(bundle_dir));
  context.semantic_map = &semantic_map;
  const std::vector<demo::CommandOutcome> outcomes = CommandStage(context, context.estimated_start, bundle_dir);
  timings.navigate = SecondsSince(start);

  spdlog::info("[6/6] writing the report");
  timings.total = SecondsSince(total_start);
  WriteReports(bundle_dir, args.seed, summary, slam, mapping, evaluation, outcomes, timings, world.robot.radius);
  staging.MoveIntoPlace(bundle_dir, out, args.keep_dataset);
  fmt::print("{}", demo::FormatSummary(slam, evaluation, outcomes, timings, out, world.robot.radius));
  return demo::AllCommandsSucceeded(outcomes, world.robot.radius) ? kExitOk : kExitCheckFailed;
}

SEMNAV_COMMAND(CommandSpec{
    "demo",
    "End to end on the built-in office: simulate, SLAM, detect, fuse, save the bundle, navigate by name, drive there",
    [](CLI::App& command) -> std::function<int()> {
      auto args = std::make_shared<DemoArgs>();
      command.add_option("--out", args->out, "Output folder (replaced only if it holds an earlier demo)")
          ->capture_default_str();
      command.add_option("--seed", args->seed, "Simulation seed")->capture_default_str();
      command.add_flag("--keep-dataset", args->keep_dataset,
                       "Keep the simulated dataset (CARMEN log, depth PNGs, ground truth) as DIR/dataset");
      command.footer(
          "Exit status: 0 when every command's goal keeps psi (the robot radius) from obstacles, lies within 1 m of "
          "the named object (or room) and the simulated robot arrived there; 3 when a check failed (report.md says "
          "which); 2 on an input or I/O error.");
      return [args] { return RunDemo(*args); };
    }});

}  // namespace
}  // namespace semnav::cli
