// Planning time and path cost on the simulator's built-in office world at 5 cm (the ground-truth
// occupancy map the simulator writes: walls and floor-standing furniture), 100 seeded start/goal
// pairs on traversable, connected cells. For each pair:
//  * exact optimum: Dijkstra (planner "dijkstra", stops when the goal is settled);
//  * A* (planner "astar", octile heuristic) - time, cells expanded, cost relative to the optimum;
//  * shortcut smoothing of the A* path - time, and its cost in the continuous version of the same
//    cost model (path_smoothing.h), compared with the raw path's continuous cost and with the
//    optimal grid cost.
// Plain main(); prints a table. Usage: nav_planner_benchmark [PAIRS] [SEED]

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <random>
#include <unistd.h>

#include "semnav/io/map_server.h"
#include "semnav/nav/cost_field.h"
#include "semnav/nav/path_smoothing.h"
#include "semnav/nav/planner.h"
#include "semnav/sim/internal/ground_truth_files.h"
#include "semnav/sim/world_io.h"

namespace {

using namespace semnav;
using namespace semnav::nav;
using Clock = std::chrono::steady_clock;

double Ms(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }
// Process CPU time: wall time is distorted when the machine is shared.
double CpuMs() { return 1000.0 * static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

double Percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(std::clamp(q * (v.size() - 1) + 0.5, 0.0, v.size() - 1.0))];
}

grid::OccupancyGrid GroundTruthGrid(const std::filesystem::path& folder) {
  const sim::World world = sim::LoadBuiltinWorld().ValueOrThrow();
  const auto yaml = folder / "map.yaml";
  sim::internal::WriteOccupancyMap(world, 0.05, yaml).ThrowIfError();
  const io::MapServerMap map = io::ReadMapServerMap(yaml).ValueOrThrow();
  return grid::OccupancyGrid::FromMessage(map.grid, grid::OccupancyGridOptions{}).ValueOrThrow();
}

void Points(const Path& p, std::vector<Eigen::Vector2d>* out) {
  out->clear();
  for (const Pose2& pose : p.poses) out->push_back(pose.translation());
}

// Per query: what A*, Dijkstra and the smoother cost and how far from optimal they are.
struct Samples {
  std::vector<double> astar_cpu, dijkstra_cpu, astar_ms, dijkstra_ms, smooth_ms, expanded_ratio, astar_err, smooth_vs_raw,
      smooth_vs_opt, lengths;
  int skipped = 0;  // start/goal pairs in disconnected pockets, redrawn
};

Samples MeasurePairs(const Costmap& costmap, const PlannerOptions& options, int pairs, unsigned seed) {
  const auto astar = MakePlanner("astar", options).ValueOrThrow();
  const auto dijkstra = MakePlanner("dijkstra", options).ValueOrThrow();
  std::vector<std::size_t> free_cells;
  for (std::size_t i = 0; i < costmap.costs().size(); ++i) {
    if (costmap.costs()[i] < kInscribedCost && !costmap.IsUnknown(costmap.CellOf(i))) free_cells.push_back(i);
  }
  std::mt19937 rng(seed);
  std::uniform_int_distribution<std::size_t> pick(0, free_cells.size() - 1);
  Samples m;
  std::vector<Eigen::Vector2d> raw_points;
  while (static_cast<int>(m.astar_ms.size()) < pairs) {
    const Pose2 start(costmap.CellCenter(costmap.CellOf(free_cells[pick(rng)])), 0.0);
    const Pose2 goal(costmap.CellCenter(costmap.CellOf(free_cells[pick(rng)])), 0.0);
    auto t0 = Clock::now();
    double c0 = CpuMs();
    const auto exact = dijkstra->Plan(costmap, start, goal);
    const double d_ms = Ms(t0);
    const double d_cpu = CpuMs() - c0;
    if (!exact.ok()) {  // a closed-off pocket: not a planning query
      ++m.skipped;
      continue;
    }
    t0 = Clock::now();
    c0 = CpuMs();
    const Path a = astar->Plan(costmap, start, goal).ValueOrThrow();
    m.astar_ms.push_back(Ms(t0));
    m.astar_cpu.push_back(CpuMs() - c0);
    m.dijkstra_cpu.push_back(d_cpu);
    t0 = Clock::now();
    const Path s = SmoothPath(costmap, a, PathSmoothingOptions{});
    m.smooth_ms.push_back(Ms(t0));
    m.dijkstra_ms.push_back(d_ms);
    m.expanded_ratio.push_back(static_cast<double>(a.expanded) / static_cast<double>(exact->expanded));
    m.astar_err.push_back(100.0 * (a.cost - exact->cost) / exact->cost);
    Points(a, &raw_points);
    const double raw_continuous = ContinuousPathCost(costmap, raw_points, options.cost_weight);
    m.smooth_vs_raw.push_back(100.0 * (s.cost - raw_continuous) / raw_continuous);
    m.smooth_vs_opt.push_back(100.0 * (s.cost - exact->cost) / exact->cost);
    m.lengths.push_back(a.length_m);
  }
  return m;
}

void PrintTable(const Samples& m) {
  fmt::print("| quantity | median | p95 | max |\n|---|---|---|---|\n");
  auto row = [](const char* name, const std::vector<double>& v, const char* fmt_spec) {
    fmt::print("| {} | {} | {} | {} |\n", name, fmt::format(fmt::runtime(fmt_spec), Percentile(v, 0.5)),
               fmt::format(fmt::runtime(fmt_spec), Percentile(v, 0.95)),
               fmt::format(fmt::runtime(fmt_spec), *std::max_element(v.begin(), v.end())));
  };
  row("A* planning time, wall (ms)", m.astar_ms, "{:.2f}");
  row("A* planning time, CPU (ms)", m.astar_cpu, "{:.2f}");
  row("Dijkstra planning time, wall (ms)", m.dijkstra_ms, "{:.2f}");
  row("Dijkstra planning time, CPU (ms)", m.dijkstra_cpu, "{:.2f}");
  row("smoothing time (ms)", m.smooth_ms, "{:.2f}");
  row("A* / Dijkstra cells expanded", m.expanded_ratio, "{:.3f}");
  row("A* cost - optimal (%)", m.astar_err, "{:.4f}");
  row("smoothed - raw A* path, continuous cost (%)", m.smooth_vs_raw, "{:+.2f}");
  row("smoothed continuous - optimal grid cost (%)", m.smooth_vs_opt, "{:+.2f}");
  row("path length (m)", m.lengths, "{:.1f}");
}

}  // namespace

int main(int argc, char** argv) {
  const int pairs = argc > 1 ? std::atoi(argv[1]) : 100;
  const unsigned seed = argc > 2 ? static_cast<unsigned>(std::atoi(argv[2])) : 42u;
  const std::filesystem::path tmp =
      std::filesystem::temp_directory_path() / fmt::format("semnav_nav_benchmark_{}", static_cast<long>(::getpid()));
  const grid::OccupancyGrid grid = GroundTruthGrid(tmp);
  std::filesystem::remove_all(tmp);
  const auto t_costmap = Clock::now();
  const Costmap costmap(grid, CostmapOptions{});
  const double costmap_ms = Ms(t_costmap);
  const Samples samples = MeasurePairs(costmap, PlannerOptions{}, pairs, seed);
  fmt::print("# nav planner benchmark: built-in office world, {} x {} cells at {:.2f} m, {} pairs (seed {}, {} "
             "disconnected pairs redrawn), costmap built in {:.1f} ms\n\n",
             grid.width(), grid.height(), grid.resolution(), pairs, seed, samples.skipped, costmap_ms);
  PrintTable(samples);
  return 0;
}
