// What the simulator costs: the built-in world's whole route with and without images (wall-clock and
// process CPU seconds, per stage), plus the per-call cost of a laser scan and of rendering each
// camera and of writing its images (thread CPU time). Plain main(); prints a table.
// Usage: sim_benchmark [--per-call-only] [OUT_TMP_DIR]
//
// Target (issue 4): the built-in world's whole route in <= 20 s on one core. Measured 2026-12-14 on
// the shared 2-core VM (RelWithDebInfo -O2 -g1, two helpers building and testing beside it, load
// 3.5-4.3): with images 14.3 and 15.7 CPU s, without images 4.6-4.9 CPU s. Per 320x240 RGB-D frame
// (best of five batches): render 0.72 ms, depth noise 0.36, depth PNG 1.5, colour PNG 0.5; per
// 640x480 monocular frame: render 2.3 ms, colour PNG 1.5-1.8. The monocular camera is 320x240 at
// 4 Hz since 2026-12-14 (was 640x480 at 2 Hz): with images 15.5 CPU s (render 0.74-0.99 ms, colour PNG
// 0.5-0.7 ms per 320x240 frame). History: 31.3 s (cv::imwrite), 17.9-24.8 s
// (libpng with a fixed Sub filter and zlib's RLE, frustum culling), then the quantised depth with no
// row filter, hoisted divisions in the render and an inline per-pixel generator for the depth noise.

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <filesystem>

#include "semnav/core/frames.h"
#include "semnav/io/png.h"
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

// CPU time of this thread: the shared VM's wall clock stretches with whatever else runs.
double ThreadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// The best of five batches: the least disturbed by the neighbours sharing the VM's cores and caches.
template <typename F>
double MicrosecondsPerCall(int calls, F&& f) {
  double best = 1e300;
  for (int batch = 0; batch < 5; ++batch) {
    const double t0 = ThreadCpuSeconds();
    for (int i = 0; i < calls; ++i) f(i);
    best = std::min(best, (ThreadCpuSeconds() - t0) * 1e6 / calls);
  }
  return best;
}

// What writing one frame costs: the depth noise and its 16-bit PNG (RGB-D only), the colour PNG.
void WriteCosts(const Scene& scene, const PinholeCamera& camera, const CameraSpec& spec, bool has_depth,
                const Pose3& T_world_camera, const std::filesystem::path& out_dir) {
  RenderOutput out;
  scene.Render(camera, T_world_camera, true, 40.0, out);
  const std::string size = fmt::format("{}x{}", camera.width(), camera.height());
  std::filesystem::create_directories(out_dir);
  if (has_depth) {
    // With and without the disparity quantisation: it changes what the PNG encoder is given.
    for (const double step : {DepthNoiseOptions{}.disparity_step, 0.0}) {
      DepthNoiseOptions noise;
      noise.disparity_step = step;
      std::mt19937_64 rng(2);
      cv::Mat noisy, depth16;
      const double noise_us = MicrosecondsPerCall(40, [&](int) {
        noisy = out.depth.clone();
        ApplyDepthNoise(noise, spec.min_depth, spec.max_depth, noisy, rng);
      });
      noisy.convertTo(depth16, CV_16UC1, 5000.0);
      const double depth_us = MicrosecondsPerCall(40, [&](int) { io::WritePng(out_dir / "depth.png", depth16).ThrowIfError(); });
      const std::string what = step > 0.0 ? "" : ", no disparity steps";
      fmt::print("| depth noise {}{} | {:.0f} |\n| write depth PNG {} ({} KB{}) | {:.0f} |\n", size, what, noise_us, size,
                 std::filesystem::file_size(out_dir / "depth.png") / 1024, what, depth_us);
    }
  }
  const double rgb_us = MicrosecondsPerCall(40, [&](int) { io::WritePng(out_dir / "rgb.png", out.bgr).ThrowIfError(); });
  fmt::print("| write colour PNG {} ({} KB) | {:.0f} |\n", size, std::filesystem::file_size(out_dir / "rgb.png") / 1024, rgb_us);
}

void PerCall(const World& world, const std::filesystem::path& out_dir) {
  const Scene scene(world);
  std::mt19937_64 rng(1);
  const Pose2 pose(13.0, 6.0, 0.3);
  const double laser_us = MicrosecondsPerCall(200, [&](int i) {
    SimulateLaserScan(scene, world.laser, LaserNoiseOptions{}, Pose2(pose.x(), pose.y(), 0.01 * i), Time(), rng);
  });
  fmt::print("\n| per call | CPU microseconds |\n|---|---|\n| laser scan, {} beams | {:.0f} |\n", world.laser.beams, laser_us);
  for (const CameraSpec* spec : {&world.rgbd, &world.mono}) {
    const PinholeCamera camera = PinholeCamera::Create(spec->intrinsics).ValueOrThrow();
    RenderOutput out;
    for (bool colour : {false, true}) {
      const double us = MicrosecondsPerCall(40, [&](int i) {
        scene.Render(camera, Pose3::FromPose2(Pose2(pose.x(), pose.y(), 0.03 * i)) * spec->T_base_camera, colour, 40.0, out);
      });
      fmt::print("| render {}x{} {} | {:.0f} |\n", camera.width(), camera.height(), colour ? "depth+ids+colour" : "depth+ids", us);
    }
    const double exact = MicrosecondsPerCall(4, [&](int i) {
      scene.RenderRayCast(camera, Pose3::FromPose2(Pose2(pose.x(), pose.y(), 0.03 * i)) * spec->T_base_camera, false, 40.0, out);
    });
    fmt::print("| ray cast {}x{} (exact path, distorted cameras) | {:.0f} |\n", camera.width(), camera.height(), exact);
    WriteCosts(scene, camera, *spec, spec == &world.rgbd, Pose3::FromPose2(pose) * spec->T_base_camera, out_dir);
  }
}

}  // namespace

int main(int argc, char** argv) {
  const bool per_call_only = argc > 1 && std::string(argv[1]) == "--per-call-only";
  const int path_arg = per_call_only ? 2 : 1;
  const std::filesystem::path tmp = argc > path_arg ? std::filesystem::path(argv[path_arg])
                                                    : std::filesystem::temp_directory_path() / "semnav_sim_benchmark";
  const World world = LoadBuiltinWorld().ValueOrThrow();
  fmt::print("Built-in world '{}': {} objects, route of {} waypoints\n\n", world.name, world.objects.size(), world.route.size());
  if (!per_call_only) {
    fmt::print("| run | sim s | m | scans | frames | wall s | CPU s | motion | laser | render | detect | write |\n");
    fmt::print("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    RunRoute(world, true, tmp / "images");
    RunRoute(world, false, tmp / "no_images");
  }
  PerCall(world, tmp / "per_call");
  std::error_code ec;
  std::filesystem::remove_all(tmp, ec);
  return 0;
}
