// `semnav slam LOG --out map.yaml --trajectory traj.txt [--config slam.yaml] [--mode graph|rbpf]`:
// 2D SLAM over a CARMEN log. Progress on stderr; a summary (scans, integrated scans, CPU time, peak
// memory) on stdout. The trajectory has one TUM pose per scan (timestamp = the scan's ipc_timestamp).

#include <fmt/format.h>
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <memory>

#include "command.h"
#include "semnav/io/carmen_log.h"
#include "semnav/io/tum_trajectory.h"
#include "semnav/slam/slam_config_io.h"
#include "semnav/slam/slam_output.h"
#include "semnav/slam/slam_runner.h"

namespace semnav::cli {
namespace {

struct Args {
  std::string log, out, trajectory, config, mode;
};

double CpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// Current resident set (MB), from /proc/self/statm; 0 where unavailable.
double CurrentRssMb() {
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  if (f == nullptr) return 0.0;
  long size = 0, resident = 0;
  const int n = std::fscanf(f, "%ld %ld", &size, &resident);
  std::fclose(f);
  return n == 2 ? static_cast<double>(resident) * 4096.0 / (1024.0 * 1024.0) : 0.0;
}

double PeakRssMb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

int Run(const Args& args) {
  slam::SlamConfig config;
  if (!args.config.empty()) config = slam::ReadSlamConfig(args.config).ValueOrThrow();
  if (!args.mode.empty()) config.mode = slam::ParseSlamMode(args.mode).ValueOrThrow();
  const auto start = std::chrono::steady_clock::now();
  const auto progress = [&start](int done, int total) {
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double rate = done / std::max(elapsed, 1e-6);
    std::fprintf(stderr, "\rslam: %d/%d scans, %.0f scans/s, ETA %.0f s, %.0f MB   ", done, total, rate,
                 (total - done) / rate, CurrentRssMb());
    if (done == total) std::fprintf(stderr, "\n");
  };
  // Streamed: the log is read scan by scan, never held whole (peak memory).
  const slam::SlamRunResult result = slam::RunSlamOnLog(args.log, config, progress, slam::MapOutput::kMessage);
  slam::WriteSlamOutputs(result, args.out, args.trajectory).ThrowIfError();
  fmt::print("mode: {}\nscans: {}\nintegrated scans: {}\n{}\ncpu time: {:.2f} s\npeak memory: {:.1f} MB\n",
             slam::SlamModeName(config.mode), result.scans, result.integrated_scans, result.details, CpuSeconds(),
             PeakRssMb());
  return kExitOk;
}

SEMNAV_COMMAND(CommandSpec{
    "slam", "2D SLAM over a CARMEN log: occupancy map + one pose per scan (TUM)",
    [](CLI::App& command) -> std::function<int()> {
      auto args = std::make_shared<Args>();
      command.add_option("LOG", args->log, "CARMEN log (.clf/.log, plain or .gz)")->required();
      command.add_option("--out", args->out, "output map (map_server YAML; PGM + PNG preview beside it)")->required();
      command.add_option("--trajectory", args->trajectory, "output trajectory, TUM format, one pose per scan")
          ->required();
      command.add_option("--config", args->config, "SLAM config YAML (keys: mode, graph.*, rbpf.*)");
      command.add_option("--mode", args->mode, "graph (default: submaps + pose graph) or rbpf (GMapping's filter)")
          ->check(CLI::IsMember({"graph", "rbpf"}));
      return [args] { return Run(*args); };
    }});

}  // namespace
}  // namespace semnav::cli
