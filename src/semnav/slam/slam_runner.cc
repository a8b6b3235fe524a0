#include "semnav/slam/slam_runner.h"

#include <fmt/format.h>

namespace semnav::slam {

Result<SlamMode> ParseSlamMode(const std::string& name) {
  if (name == "graph") return SlamMode::kGraph;
  if (name == "rbpf") return SlamMode::kRbpf;
  return MakeError(ErrorCode::kInvalidArgument, "unknown SLAM mode '" + name + "' (expected graph or rbpf)")
      .WithField("mode");
}

const char* SlamModeName(SlamMode mode) { return mode == SlamMode::kGraph ? "graph" : "rbpf"; }

namespace {

template <typename Engine>
void Feed(Engine& engine, const std::vector<io::CarmenLaser>& scans, const std::function<void(int, int)>& progress) {
  const int total = static_cast<int>(scans.size());
  for (int i = 0; i < total; ++i) {
    const io::CarmenLaser& s = scans[static_cast<std::size_t>(i)];
    engine.AddScan(s.scan, s.odom_pose);
    if (progress && ((i + 1) % 500 == 0 || i + 1 == total)) progress(i + 1, total);
  }
  engine.Finish();
}

}  // namespace

SlamRunResult RunSlam(const std::vector<io::CarmenLaser>& scans, const SlamConfig& config,
                      const std::function<void(int, int)>& progress) {
  if (scans.empty()) {
    throw SemnavError(MakeError(ErrorCode::kInvalidArgument,
                                "the log has no laser scans with odometry (FLASER / ROBOTLASER1 lines): nothing to map"));
  }
  SlamRunResult result;
  result.scans = static_cast<int>(scans.size());
  if (config.mode == SlamMode::kGraph) {
    GraphSlam slam(config.graph);
    Feed(slam, scans, progress);
    result.trajectory = slam.Trajectory();
    result.map = slam.BuildMap();
    const GraphSlamStats& s = slam.stats();
    result.integrated_scans = s.nodes;
    result.details = fmt::format("submaps {}, loop closures {} of {} searches, front-end rescues {}, optimisations {}, submap memory {} MB",
                                 s.submaps, s.loop_closures, s.loop_searches, s.rescues, s.optimizations, s.submap_bytes >> 20);
  } else {
    Rbpf slam(config.rbpf);
    Feed(slam, scans, progress);
    result.trajectory = slam.Trajectory();
    result.map = slam.BuildMap();
    const RbpfStats& s = slam.stats();
    result.integrated_scans = s.updates;
    result.details = fmt::format("particles {}, resamplings {}, map tiles {} ({} MB)", s.particles, s.resamplings,
                                 s.live_tiles, s.tile_bytes >> 20);
  }
  return result;
}

}  // namespace semnav::slam
