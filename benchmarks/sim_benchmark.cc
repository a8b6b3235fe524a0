// What the simulator costs: the built-in world's whole route with and without images (wall-clock and
// process CPU seconds, per stage), plus the per-call cost of a laser scan and of rendering each
// camera. Plain main(); prints a table. Usage: sim_benchmark [OUT_TMP_DIR]
//
// Target (issue 4): the built-in world's whole route in <= 20 s on one core. Measured 2026-12-13/14
// on the shared 2-core VM, RelWithDebInfo -O2 -g1, four runs of the same binary: with images 17.9,
// 20.3, 23.6 and 24.8 CPU s (the VM's speed varies by about 30 % from run to run, idle or not;
// render about 7.4-8.8 s, write 11.7-15.0 s), without images 5.5-7.8 CPU s. So the target is met
// only on some runs. Before libpng with a fixed filter (io/png.h) and frustum culling: 31.3 CPU s.

#include <fmt/format.h>

#include <chrono>
#include <ctime>
#include <filesystem>

#include "semnav/core/frames.h"
#include "semnav/sim/scene.h"
#include "semnav/sim/sensors.h"
#include "semnav/sim/simulator.h"
#include "semnav/sim/world_io.h"

namespace {

using namespace semnav;
using namespace semnav::sim;

double CpuSeconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

void RunRoute(const World& world, bool images, const std::filesystem::path& out) {
  SimulatorOptions options;
  options.write_images = images;
  const double cpu0 = CpuSeconds();
  const SimulationSummary s = Simulate(world, std::string(BuiltinWorldYaml()), options, out).ValueOrThrow();
  const double cpu = CpuSeconds() - cpu0;
  fmt::print("| {:9} | {:6.1f} | {:6.1f} | {:5} | {:5} | {:6.2f} | {:6.2f} | {:6.2f} | {:6.2f} | {:6.2f} | {:6.2f} | {:6.2f} |\n",
             images ? "images" : "no images", s.simulated_seconds, s.distance_m, s.scans, s.rgbd_frames + s.mono_frames,
             s.total_seconds, cpu, s.motion_seconds, s.laser_seconds, s.render_seconds, s.detect_seconds, s.write_seconds);
}

template <typename F>
double MicrosecondsPerCall(int calls, F&& f) {
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < calls; ++i) f(i);
  return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count() / calls;
}

void PerCall(const World& world) {
  const Scene scene(world);
  std::mt19937_64 rng(1);
  const Pose2 pose(13.0, 6.0, 0.3);
  const double laser_us = MicrosecondsPerCall(500, [&](int i) {
    SimulateLaserScan(scene, world.laser, LaserNoiseOptions{}, Pose2(pose.x(), pose.y(), 0.01 * i), Time(), rng);
  });
  fmt::print("\n| per call | microseconds |\n|---|---|\n| laser scan, {} beams | {:.0f} |\n", world.laser.beams, laser_us);
  for (const CameraSpec* spec : {&world.rgbd, &world.mono}) {
    const PinholeCamera camera = PinholeCamera::Create(spec->intrinsics).ValueOrThrow();
    RenderOutput out;
    for (bool colour : {false, true}) {
      const double us = MicrosecondsPerCall(100, [&](int i) {
        scene.Render(camera, Pose3::FromPose2(Pose2(pose.x(), pose.y(), 0.03 * i)) * spec->T_base_camera, colour, 40.0, out);
      });
      fmt::print("| render {}x{} {} | {:.0f} |\n", camera.width(), camera.height(), colour ? "depth+ids+colour" : "depth+ids", us);
    }
    const double exact = MicrosecondsPerCall(10, [&](int i) {
      scene.RenderRayCast(camera, Pose3::FromPose2(Pose2(pose.x(), pose.y(), 0.03 * i)) * spec->T_base_camera, false, 40.0, out);
    });
    fmt::print("| ray cast {}x{} (exact path, distorted cameras) | {:.0f} |\n", camera.width(), camera.height(), exact);
  }
}

}  // namespace

int main(int argc, char** argv) {
  const std::filesystem::path tmp = argc > 1 ? std::filesystem::path(argv[1]) : std::filesystem::temp_directory_path() / "semnav_sim_benchmark";
  const World world = LoadBuiltinWorld().ValueOrThrow();
  fmt::print("Built-in world '{}': {} objects, route of {} waypoints\n\n", world.name, world.objects.size(), world.route.size());
  fmt::print("| run | sim s | m | scans | frames | wall s | CPU s | motion | laser | render | detect | write |\n");
  fmt::print("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  RunRoute(world, true, tmp / "images");
  RunRoute(world, false, tmp / "no_images");
  PerCall(world);
  std::error_code ec;
  std::filesystem::remove_all(tmp, ec);
  return 0;
}
