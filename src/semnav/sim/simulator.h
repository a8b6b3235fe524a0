#pragma once

// One simulated run of the robot along a route through a World: physics at `step`, encoders and
// odometry (ODOM + raw ticks + TRUEPOS in the CARMEN log), laser scans, RGB-D and monocular frames
// with simulated detections, all written as a dataset (docs/DATASET.md). Deterministic: the same
// world, options and seed give byte-identical files.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "semnav/core/error.h"
#include "semnav/sim/detector.h"
#include "semnav/sim/robot.h"
#include "semnav/sim/sensors.h"
#include "semnav/sim/world.h"
#include "semnav/sim/world_io.h"

namespace semnav::sim {

struct SimulatorOptions {
  std::uint64_t seed = 1;
  std::optional<Route> route;        // default: the world's route
  double duration = 0.0;             // s of simulated time; 0 = until the route's end
  double max_duration = 3600.0;      // s: safety stop when the route cannot be finished
  double step = 0.01;                // s, physics / encoder step
  double odometry_rate = 10.0;       // Hz: ODOM, WHEELTICKS and TRUEPOS lines
  bool write_images = true;          // false: no PNGs (detections, poses and logs are still written)
  // Lighter runs for consumers that read only depth and detections (the demo). Noisy 16-bit depth
  // PNGs compress poorly and writing them dominates a full run, so these cut most of its time:
  bool write_rgb = true;             // false: colour is neither rendered nor written (depth still is)
  bool depth_only_with_detections = false;  // true: a depth PNG only for frames with >= 1 detection
  bool rgbd = true;                  // simulate the RGB-D camera (if the world enables it)
  bool mono = true;                  // simulate the monocular camera (if the world enables it)
  double render_far = 40.0;          // m: farthest surface the cameras render
  double start_time = 1700000000.0;  // s: timestamp of the first step
  EncoderErrorOptions encoders;
  FollowerOptions follower;
  LaserNoiseOptions laser;
  DepthNoiseOptions depth;
  SimulatedDetectorOptions detector;
  Status Validate() const;
};

struct SimulationSummary {
  double simulated_seconds = 0.0;
  double distance_m = 0.0;
  bool route_completed = false;
  int scans = 0;
  int odometry_messages = 0;
  int rgbd_frames = 0;
  int mono_frames = 0;
  int detections = 0;
  double final_odometry_error_m = 0.0;   // |odometry - ground truth| at the end
  // Wall-clock seconds per stage.
  double motion_seconds = 0.0, laser_seconds = 0.0, render_seconds = 0.0, detect_seconds = 0.0,
         write_seconds = 0.0, total_seconds = 0.0;
};

// Called now and then with the fraction of the route done (0..1).
using ProgressCallback = std::function<void(double fraction, const SimulationSummary& so_far)>;

// Simulates and writes the dataset to `out_dir`. Files are written into a sibling folder first and
// moved into place at the end, so a failed run leaves nothing; an existing `out_dir` is replaced
// only if it is empty or a previous semnav dataset (has dataset.json). `world_yaml` is copied to
// out_dir/world.yaml.
Result<SimulationSummary> Simulate(const World& world, const std::string& world_yaml, const SimulatorOptions& options,
                                   const std::filesystem::path& out_dir, const ProgressCallback& progress = {});

}  // namespace semnav::sim
