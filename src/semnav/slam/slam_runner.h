#pragma once

// Runs a SLAM mode over the scans of a log: the engine behind `semnav slam` and the benchmark.

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "semnav/grid/occupancy_grid.h"
#include "semnav/io/carmen_log.h"
#include "semnav/slam/graph_slam.h"
#include "semnav/slam/odometry_interpolator.h"
#include "semnav/slam/rbpf.h"

namespace semnav::slam {

enum class SlamMode {
  kGraph,  // default: submaps + pose graph with loop closures (graph_slam.h)
  kRbpf,   // GMapping's Rao-Blackwellized particle filter (rbpf.h)
};
Result<SlamMode> ParseSlamMode(const std::string& name);
const char* SlamModeName(SlamMode mode);

struct SlamConfig {
  SlamMode mode = SlamMode::kGraph;
  GraphSlamOptions graph;
  RbpfOptions rbpf;
  // Logs read from a file: each scan's odometry at its own time (odometry_interpolator.h).
  OdometryInterpolationOptions odometry;
  // Forward offset of the laser from base_link (m), T_base_link_laser = (offset, 0, 0): the engines
  // track the laser (odometry T_odom_base_link * T_base_link_laser), the trajectory is of base_link.
  // Unset: RunSlamOnLog takes the log's PARAM robot_frontlaser_offset (0 if absent), RunSlam 0.
  std::optional<double> laser_forward_offset;

  Status Validate() const;
};

// What RunSlam* builds as the map.
enum class MapOutput {
  kGrid,     // SlamRunResult::map, the log-odds grid (what the rest of semnav consumes)
  kMessage,  // only SlamRunResult::map_message, built tile by tile (big logs: the grid costs 9 B/cell)
};

struct SlamRunResult {
  std::vector<Pose2> trajectory;  // T_map_base_link of every scan, in input order
  std::vector<Time> stamps;       // the scans' header stamps (ipc_timestamp), same order
  grid::OccupancyGrid map{grid::OccupancyGridOptions{}};  // MapOutput::kGrid (else empty)
  msg::OccupancyGrid map_message;                         // MapOutput::kMessage (else empty)
  int scans = 0;
  int integrated_scans = 0;       // nodes (graph) / filter updates (rbpf)
  std::string details;            // one line of mode-specific counters
};

// `progress(done, total)` is called every few hundred scans. Throws SemnavError when `scans` is empty.
SlamRunResult RunSlam(const std::vector<io::CarmenLaser>& scans, const SlamConfig& config,
                      const std::function<void(int, int)>& progress = {}, MapOutput output = MapOutput::kGrid);

// The same over a CARMEN log, streamed: scans are read one at a time (a counting pass first gives
// the total for the progress), so the log is never held in memory. Throws SemnavError naming the
// file when it has no laser scans with odometry.
SlamRunResult RunSlamOnLog(const std::filesystem::path& log, const SlamConfig& config,
                           const std::function<void(int, int)>& progress = {}, MapOutput output = MapOutput::kGrid);

}  // namespace semnav::slam
