#include "semnav/slam/slam_runner.h"

#include <fmt/format.h>

#include <cmath>
#include <map>
#include <string>

namespace semnav::slam {

Result<SlamMode> ParseSlamMode(const std::string& name) {
  if (name == "graph") return SlamMode::kGraph;
  if (name == "rbpf") return SlamMode::kRbpf;
  return MakeError(ErrorCode::kInvalidArgument, "unknown SLAM mode '" + name + "' (expected graph or rbpf)")
      .WithField("mode");
}

const char* SlamModeName(SlamMode mode) { return mode == SlamMode::kGraph ? "graph" : "rbpf"; }

Status SlamConfig::Validate() const {
  if (laser_forward_offset && !std::isfinite(*laser_forward_offset)) {
    return MakeError(ErrorCode::kInvalidArgument, "must be a finite number of metres").WithField("laser_forward_offset");
  }
  for (Status s : {graph.Validate(), rbpf.Validate(), odometry.Validate()}) {
    if (!s.ok()) return s;
  }
  return Status::Ok();
}

namespace {

constexpr const char* kNoScans = "no laser scans with odometry (FLASER / ROBOTLASER1 lines): nothing to map";

// Yields the next scan with odometry (pointer valid until the next call), or nullptr at the end.
using ScanSource = std::function<const io::CarmenLaser*()>;

// The engines see the laser's own odometry, T_odom_laser = T_odom_base_link * T_base_link_laser: scans
// are in the laser frame, and a laser ahead of the wheel axis moves sideways when the robot turns on
// the spot, which base_link odometry fed as the laser's would not predict.
template <typename Engine>
void Feed(Engine& engine, const ScanSource& next, int total, const Pose2& T_base_link_laser,
          const std::function<void(int, int)>& progress, MapOutput output, SlamRunResult* result) {
  int done = 0;
  while (const io::CarmenLaser* s = next()) {
    engine.AddScan(s->scan, s->odom_pose * T_base_link_laser);
    result->stamps.push_back(s->scan.header.stamp);
    ++done;
    if (progress && (done % 500 == 0 || done == total)) progress(done, total);
  }
  engine.Finish();
  result->scans = done;
  result->trajectory = engine.Trajectory();
  const Pose2 T_laser_base_link = T_base_link_laser.inverse();
  for (Pose2& T_map_laser : result->trajectory) T_map_laser = T_map_laser * T_laser_base_link;
  if (output == MapOutput::kGrid) {
    result->map = engine.BuildMap();
  } else {
    result->map_message = engine.BuildMapMessage();
  }
}

SlamRunResult Run(const ScanSource& next, int total, const SlamConfig& config, double laser_forward_offset,
                  const std::function<void(int, int)>& progress, MapOutput output) {
  config.Validate().ThrowIfError();
  const Pose2 T_base_link_laser(laser_forward_offset, 0.0, 0.0);
  SlamRunResult result;
  result.stamps.reserve(static_cast<std::size_t>(total));
  if (config.mode == SlamMode::kGraph) {
    GraphSlam slam(config.graph);
    Feed(slam, next, total, T_base_link_laser, progress, output, &result);
    const GraphSlamStats& s = slam.stats();
    result.integrated_scans = s.nodes;
    result.details = fmt::format("submaps {}, loop closures {} of {} searches, front-end rescues {}, optimisations {}, submap memory {} MB",
                                 s.submaps, s.loop_closures, s.loop_searches, s.rescues, s.optimizations, s.submap_bytes >> 20);
  } else {
    Rbpf slam(config.rbpf);
    Feed(slam, next, total, T_base_link_laser, progress, output, &result);
    const RbpfStats& s = slam.stats();
    result.integrated_scans = s.updates;
    result.details = fmt::format("particles {}, resamplings {}, map tiles {} ({} MB)", s.particles, s.resamplings,
                                 s.live_tiles, s.tile_bytes >> 20);
  }
  return result;
}

bool IsScanWithOdometry(const io::CarmenRecord& record) {
  return record.type == io::CarmenRecordType::kLaser && record.laser.has_pose;
}

}  // namespace

SlamRunResult RunSlam(const std::vector<io::CarmenLaser>& scans, const SlamConfig& config,
                      const std::function<void(int, int)>& progress, MapOutput output) {
  if (scans.empty()) throw SemnavError(MakeError(ErrorCode::kInvalidArgument, std::string("the log has ") + kNoScans));
  std::size_t i = 0;
  const ScanSource next = [&scans, &i]() -> const io::CarmenLaser* { return i < scans.size() ? &scans[i++] : nullptr; };
  return Run(next, static_cast<int>(scans.size()), config, config.laser_forward_offset.value_or(0.0), progress, output);
}

SlamRunResult RunSlamOnLog(const std::filesystem::path& log, const SlamConfig& config,
                           const std::function<void(int, int)>& progress, MapOutput output) {
  int total = 0;
  io::CarmenRecord record;
  double range_max = 0.0;
  std::map<std::string, std::string> params;
  {
    io::CarmenReader counter(log);
    range_max = counter.flaser_range_max();
    while (counter.Next(&record)) {
      total += IsScanWithOdometry(record) ? 1 : 0;
      if (record.type == io::CarmenRecordType::kParam) params[record.param.name] = record.param.value;
    }
  }
  if (total == 0) throw SemnavError(MakeError(ErrorCode::kInvalidArgument, kNoScans).WithFile(log.string()));
  // The main pass reuses the sensor maximum found by the first reader (no third pass over the file).
  io::CarmenReaderOptions options;
  if (range_max > 0.0) options.flaser_range_max = range_max;
  io::CarmenReader reader(log, options);
  OdometryInterpolator interpolator(config.odometry);
  io::CarmenLaser current;
  bool at_end = false;
  const ScanSource next = [&]() -> const io::CarmenLaser* {
    while (!interpolator.Pop(&current)) {
      if (at_end) return nullptr;
      if (!reader.Next(&record)) {
        at_end = true;
        interpolator.Flush();
      } else if (record.type == io::CarmenRecordType::kOdometry) {
        interpolator.AddOdometry(record.odometry.header.stamp, record.odometry.pose);
      } else if (IsScanWithOdometry(record)) {
        interpolator.AddScan(record.laser);
      }
    }
    return &current;
  };
  return Run(next, total, config, config.laser_forward_offset.value_or(io::FrontLaserOffset(params)), progress, output);
}

}  // namespace semnav::slam
