// `semnav scan-to-grid LOG --out map.yaml [--resolution 0.05]`: ray-casts every scan of a CARMEN log at
// its raw odometry pose into an occupancy grid and writes map.pgm + map.png (preview) + map.yaml
// (map_server format; the YAML last). A bad log writes nothing.

#include <fmt/format.h>

#include <chrono>
#include <cstdio>

#include "command.h"
#include "semnav/io/map_server.h"
#include "semnav/io/png.h"
#include "semnav/io/raw_odometry_map.h"

namespace semnav::cli {
namespace {

struct ScanToGridArgs {
  std::string log;
  std::string out;
  double resolution = 0.05;
  double range_max = 0.0;
  double max_hit_range = grid::ScanInsertionOptions{}.max_hit_range;
};

std::filesystem::path PreviewPath(const std::filesystem::path& yaml) {
  return yaml.parent_path() / (yaml.stem().string() + ".png");
}

int Run(const ScanToGridArgs& args) {
  const auto start = std::chrono::steady_clock::now();
  io::CarmenReaderOptions reader_options;
  reader_options.flaser_range_max = args.range_max;
  std::map<std::string, std::string> params;
  const std::vector<io::CarmenLaser> scans = io::LoadScans(args.log, reader_options, &params);
  if (scans.empty()) {
    throw SemnavError(MakeError(ErrorCode::kInvalidArgument, "the log has no scan with an odometry pose").WithFile(args.log));
  }
  std::fprintf(stderr, "scan-to-grid: %zu scans read from %s\n", scans.size(), args.log.c_str());

  io::RawOdometryMapOptions options;
  options.grid.resolution = args.resolution;
  options.insertion.max_hit_range = args.max_hit_range;
  options.laser_forward_offset = io::FrontLaserOffset(params);
  options.progress = [](std::size_t done, std::size_t total) {
    std::fprintf(stderr, "scan-to-grid: %zu/%zu scans inserted\n", done, total);
  };
  const io::RawOdometryMap map = io::BuildRawOdometryMap(scans, options);
  const msg::OccupancyGrid message = map.grid.ToMessage();

  const std::filesystem::path yaml(args.out);
  const cv::Mat preview = io::MapPreviewImage(message, map.trajectory);
  // The preview first, then map_server's pgm and, last, the yaml that refers to it.
  io::WritePng(PreviewPath(yaml), preview).ThrowIfError();
  io::WriteMapServerMap(yaml, message).ThrowIfError();

  const auto counts = map.grid.CountStates();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  fmt::print("wrote {} ({} x {} cells at {:.3f} m; free {}, occupied {}, unknown {}), {}.pgm, {}\n", yaml.string(),
             map.grid.width(), map.grid.height(), map.grid.resolution(), counts.free, counts.occupied, counts.unknown,
             (yaml.parent_path() / yaml.stem()).string(), PreviewPath(yaml).string());
  fmt::print("scans {}: beams marking a hit {}, no-return beams clearing {}, invalid readings {}; {:.1f} s\n",
             scans.size(), map.totals.hits, map.totals.cleared, map.totals.skipped, seconds);
  return kExitOk;
}

SEMNAV_COMMAND(CommandSpec{
    "scan-to-grid", "Ray-cast every scan of a CARMEN log at its raw odometry pose into a map_server map",
    [](CLI::App& command) -> std::function<int()> {
      auto args = std::make_shared<ScanToGridArgs>();
      command.add_option("LOG", args->log, "CARMEN log (.clf/.log, plain or .gz)")->required();
      command.add_option("--out", args->out, "Output map.yaml (map.pgm and map.png are written beside it)")
          ->required();
      command.add_option("--resolution", args->resolution, "Cell size in metres")
          ->capture_default_str()
          ->check(CLI::PositiveNumber);
      command.add_option("--range-max", args->range_max,
                         "FLASER sensor maximum in m (default: from the log, see log-info)")
          ->check(CLI::NonNegativeNumber);
      command.add_option("--max-hit-range", args->max_hit_range, "Readings beyond this many metres only clear space")
          ->capture_default_str()
          ->check(CLI::PositiveNumber);
      return [args] { return Run(*args); };
    }});

}  // namespace
}  // namespace semnav::cli
