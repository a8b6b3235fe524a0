// How accurate is one front-end registration, free of everything else graph SLAM does? On the
// simulator's built-in route (ground truth known), for every 25th scan: a submap is built from the
// scans 10..1 before it at their TRUE poses, exactly as GraphSlam builds its active submaps
// (internal::Submap, the default GraphSlamOptions resolution / field / max range), and the scan is
// refined against it (RefineScanMatch, no prior) from its true pose and from a known offset
// (2 cm, -1 cm, 0.5 deg). The table gives the mean |error| of the refined pose, the mean number of
// accepted iterations, and the same with 100 instead of 20 iterations.
//
// Why this exists: the SLAM error of a whole simulated run (semnav sim + semnav slam vs ground truth)
// is chaotic -- a 1e-4 deg change in one match changes which loop closures are accepted, and the
// mean error of a seed moves by +-0.05 m -- so it cannot tell a better matcher from a worse one. The
// figures here are deterministic per seed and isolate the matcher and the field.
//
// Measured 2026-12-14 (build/release, 154 registrations per seed; mean |error| of the refined pose,
// deg (mean signed deg) / mm; `slam_registration_benchmark 1 2 3`):
//   | seed | kernels                             | from truth          | from offset         | offset, 100 it. |
//   | 1    | binary, cell-centred (before 7e612e4) | 0.125 / 11.1      | 0.146 / 12.3        | 0.146 / 12.3    |
//   | 1    | x P(occupied), cell-centred         | 0.117 (+0.001) / 10.9 | 0.123 (+0.008) / 11.7 | 0.122 / 11.7 |
//   | 1    | x P(occupied), sub-cell (default)   | 0.104 (-0.003) / 8.5  | 0.111 (+0.001) / 8.9  | 0.112 / 9.0  |
//   | 2    | cell-centred / sub-cell  | 0.120 / 0.114 deg, 11.1 / 7.9 mm | 0.129 / 0.115, 11.4 / 8.4 | 0.128 / 0.115 |
//   | 3    | cell-centred / sub-cell  | 0.112 / 0.103 deg, 11.6 / 7.7 mm | 0.120 / 0.110, 11.8 / 8.5 | 0.120 / 0.109 |
// (The cell-centred rows moved by < 0.006 deg from the figures before the fields grew a kernel-radius
// margin beyond the grid.) 100 iterations change nothing: the 20-iteration budget is not what limits
// the front end, the field is. Sub-cell kernels (internal/submap.h) cut the translation error by a
// quarter; the signed means show no rotational bias. A probe with 2.5 cm cells and sigma 2.5 cm
// roughly halved the rotation error, but costs 4x the submap memory and was far worse on aces; a
// negative-log-likelihood residual sqrt(-2 ln f) instead of 1 - f was worse here (0.146-0.159 deg
// from offset) and on aces (0.0392 m). See docs/ARCHITECTURE.md "SLAM front end: accuracy".
//
// Plain main(); usage: slam_registration_benchmark [SEED...] (default 1 2 3). Writes the simulated
// dataset to a temporary folder and removes it.

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <vector>

#include "semnav/io/carmen_log.h"
#include "semnav/io/tum_trajectory.h"
#include "semnav/sim/simulator.h"
#include "semnav/sim/world_io.h"
#include "semnav/slam/graph_slam.h"
// A diagnosis tool of the SLAM module's internals (like object_map_diagnosis.h for objects): it
// builds the same submaps GraphSlam builds, which is the point.
#include "semnav/slam/internal/submap.h"
#include "semnav/slam/scan_matcher.h"
#include "semnav/slam/scan_points.h"

namespace {

using namespace semnav;
using namespace semnav::slam;

struct Scan {
  msg::LaserScan scan;
  Pose2 truth;  // T_map_base_link = T_map_laser (the simulated laser sits at the robot centre)
};

// Simulates the built-in route (no cameras) and pairs every scan with its ground-truth pose.
std::vector<Scan> SimulatedScans(std::uint64_t seed, const std::filesystem::path& dir) {
  const sim::World world = sim::LoadBuiltinWorld().ValueOrThrow();
  sim::SimulatorOptions options;
  options.seed = seed;
  options.write_images = false;
  options.rgbd = false;
  options.mono = false;
  sim::Simulate(world, std::string(sim::BuiltinWorldYaml()), options, dir).ValueOrThrow();
  std::map<std::int64_t, Pose2> truth;
  for (const auto& p : io::ReadTumTrajectory(dir / "ground_truth" / "trajectory.txt").ValueOrThrow()) {
    truth[std::llround(p.stamp.seconds() * 1e3)] = p.pose.ToPose2();
  }
  std::vector<Scan> scans;
  io::CarmenReader reader(dir / "log.clf");
  io::CarmenRecord record;
  while (reader.Next(&record)) {
    if (record.type != io::CarmenRecordType::kLaser) continue;
    const auto it = truth.find(std::llround(record.laser.scan.header.stamp.seconds() * 1e3));
    if (it != truth.end()) scans.push_back({record.laser.scan, it->second});
  }
  return scans;
}

struct Stats {
  double rotation_deg = 0.0;
  double signed_deg = 0.0;
  double translation_mm = 0.0;
  double iterations = 0.0;
  int n = 0;
  void Add(const Pose2& truth, const ScanMatchResult& r) {
    const Pose2 d = truth.between(r.pose);
    rotation_deg += std::abs(RadToDeg(d.theta()));
    signed_deg += RadToDeg(d.theta());
    translation_mm += 1e3 * d.translation().norm();
    iterations += r.iterations;
    ++n;
  }
  std::string Row() const {
    return fmt::format("{:.3f} ({:+.3f}) | {:.1f} | {:.1f}", rotation_deg / n, signed_deg / n, translation_mm / n,
                       iterations / n);
  }
};

// One row per field variant: cell-centred kernels (before) and the default.
void Run(std::uint64_t seed) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / fmt::format("semnav_slam_registration_{}", seed);
  const std::vector<Scan> scans = SimulatedScans(seed, dir);
  std::filesystem::remove_all(dir);
  const GraphSlamOptions graph;  // the defaults GraphSlam runs with
  internal::SubmapOptions submap_options;
  submap_options.grid = graph.map;
  submap_options.grid.resolution = graph.resolution;
  submap_options.insertion = graph.insertion;
  submap_options.insertion.max_hit_range = graph.max_range;
  submap_options.field = graph.field;
  submap_options.field_by_occupancy = graph.front_end_field_by_occupancy;
  RefineOptions converged = graph.front_end;
  converged.max_iterations = 100;
  const Pose2 offset(0.02, -0.01, DegToRad(0.5));
  for (const bool sub_cell : {false, graph.sub_cell_field}) {
    submap_options.sub_cell_field = sub_cell;
    Stats from_truth, from_offset, from_offset_converged;
    constexpr std::size_t kBack = 10;
    for (std::size_t i = 2 * kBack; i < scans.size(); i += 25) {
      internal::Submap submap(scans[i - kBack].truth, submap_options);
      for (std::size_t j = i - kBack; j < i; j += 2) submap.Insert(scans[j].scan, scans[j].truth);
      const auto points = ScanPoints(scans[i].scan, graph.max_range);
      const Pose2& truth = scans[i].truth;
      from_truth.Add(truth, RefineScanMatch(submap.field(), points, truth, std::nullopt, graph.front_end));
      from_offset.Add(truth, RefineScanMatch(submap.field(), points, truth * offset, std::nullopt, graph.front_end));
      from_offset_converged.Add(truth,
                                RefineScanMatch(submap.field(), points, truth * offset, std::nullopt, converged));
    }
    fmt::print("| {} | {} | {} | {} | {} | {} |\n", seed, sub_cell ? "sub-cell" : "cell-centred", from_truth.n,
               from_truth.Row(), from_offset.Row(), from_offset_converged.Row());
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::uint64_t> seeds;
  for (int i = 1; i < argc; ++i) seeds.push_back(std::strtoull(argv[i], nullptr, 10));
  if (seeds.empty()) seeds = {1, 2, 3};
  fmt::print("Front-end registration error on the simulator's built-in route (submap of the 10 previous scans at true poses)\n\n");
  fmt::print(
      "| seed | kernels | scans | from truth: deg (signed) | mm | iterations | from offset: deg (signed) | mm | "
      "iterations | offset, 100 it.: deg (signed) | mm | iterations |\n");
  fmt::print("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (std::uint64_t seed : seeds) Run(seed);
  return 0;
}
