// `semnav sim [WORLD] --out DIR`: simulate the robot along a route through a world and write a
// dataset (CARMEN log, TUM RGB-D folders, detections, ground truth; docs/DATASET.md).

#include <fmt/format.h>

#include <cstdio>

#include "command.h"
#include "semnav/core/atomic_file.h"
#include "semnav/sim/simulator.h"
#include "semnav/sim/world_io.h"

namespace semnav::cli {
namespace {

struct SimArgs {
  std::string world;
  std::string out;
  std::uint64_t seed = 1;
  std::string route;
  double duration = 0.0;
  bool no_images = false;
  bool no_rgb = false;
  bool depth_only_with_detections = false;
  bool no_mono = false;
  bool no_rgbd = false;
  bool light = false;
};

int RunSim(const SimArgs& args) {
  std::string yaml;
  sim::World world;
  if (args.world.empty()) {
    yaml = std::string(sim::BuiltinWorldYaml());
    world = sim::LoadBuiltinWorld().ValueOrThrow();
  } else {
    yaml = ReadFile(args.world).ValueOrThrow();
    world = sim::ParseWorld(yaml, args.world).ValueOrThrow();
  }
  sim::SimulatorOptions options;
  options.seed = args.seed;
  options.duration = args.duration;
  options.write_images = !args.no_images;
  options.write_rgb = !args.no_rgb;
  options.depth_only_with_detections = args.depth_only_with_detections;
  options.mono = !args.no_mono;
  options.rgbd = !args.no_rgbd;
  if (args.light) {  // what `semnav demo` writes
    options.write_rgb = false;
    options.depth_only_with_detections = true;
  }
  if (!args.route.empty()) options.route = sim::LoadRoute(args.route).ValueOrThrow();
  fmt::print(stderr, "sim: world '{}' ({} walls, {} rooms, {} objects), seed {}\n", world.name, world.walls.size(),
             world.rooms.size(), world.objects.size(), args.seed);
  int last_percent = -10;
  const auto progress = [&](double fraction, const sim::SimulationSummary& s) {
    const int percent = static_cast<int>(fraction * 100.0);
    if (percent < last_percent + 10) return;
    last_percent = percent;
    fmt::print(stderr, "sim: {:3d}% of the route, {:.0f} s simulated, {} scans, {} frames\n", percent,
               s.simulated_seconds, s.scans, s.rgbd_frames + s.mono_frames);
  };
  const sim::SimulationSummary s = sim::Simulate(world, yaml, options, args.out, progress).ValueOrThrow();
  fmt::print(stderr,
             "sim: wrote {} ({:.1f} s simulated, {:.1f} m, route {}; {} scans, {} odometry, {} RGB-D + {} mono frames, "
             "{} detections; odometry drift {:.2f} m)\n"
             "sim: {:.2f} s wall clock (motion {:.2f}, laser {:.2f}, render {:.2f}, detect {:.2f}, write {:.2f})\n",
             args.out, s.simulated_seconds, s.distance_m, s.route_completed ? "completed" : "NOT completed", s.scans,
             s.odometry_messages, s.rgbd_frames, s.mono_frames, s.detections, s.final_odometry_error_m, s.total_seconds,
             s.motion_seconds, s.laser_seconds, s.render_seconds, s.detect_seconds, s.write_seconds);
  return kExitOk;
}

SEMNAV_COMMAND(CommandSpec{
    "sim", "Simulate the robot in a world (default: the built-in office) and write a dataset",
    [](CLI::App& app) -> std::function<int()> {
      auto args = std::make_shared<SimArgs>();
      app.add_option("world", args->world, "World YAML file (docs/DATASET.md); omitted: the built-in office world");
      app.add_option("--out", args->out, "Output dataset folder")->required();
      app.add_option("--seed", args->seed, "Random seed (same seed = byte-identical output)");
      app.add_option("--route", args->route, "Route YAML: {start_yaw_deg, waypoints: [[x, y], ...]}");
      app.add_option("--duration", args->duration, "Stop after this many simulated seconds (0 = end of the route)")
          ->check(CLI::NonNegativeNumber);
      app.add_flag("--no-images", args->no_images, "Write no PNG images (detections, poses and logs still)");
      app.add_flag("--no-rgb", args->no_rgb,
                   "Neither render nor write colour images (depth, detections and logs still): a faster run for "
                   "tools that read only depth and detections, such as build-map");
      app.add_flag("--depth-only-with-detections", args->depth_only_with_detections,
                   "Write a depth image only for frames with at least one detection");
      app.add_flag("--no-mono", args->no_mono, "Leave out the monocular camera");
      app.add_flag("--no-rgbd", args->no_rgbd, "Leave out the RGB-D camera");
      app.add_flag("--light", args->light,
                   "No colour images, and depth only for frames with detections (what `semnav demo` writes)");
      return [args] { return RunSim(*args); };
    }});

}  // namespace
}  // namespace semnav::cli
