#pragma once

// Summary figures of a CARMEN log (`semnav log-info`), computed the way the table of
// ../shared/datasets/laser/README.md was (checked against all five logs there):
//  * line counts per line type, comments excluded;
//  * time span = max - min of the ipc timestamps of all ODOM, laser and SEMNAV_TICKS lines
//    (not last - first: file order is not time order; PARAM timestamps are excluded: freiburg-campus
//    stamps its PARAMs in absolute time and its data in relative time);
//  * odometry path length = sum of the planar distances between consecutive odometry poses of the
//    laser lines (FLASER second triple, ROBOTLASER1 robot pose) in file order. The README's figures
//    are these, not the ODOM-line path (intel: 508.35 m from FLASER vs 509.14 m from ODOM lines;
//    freiburg-campus: 1754 m vs 1849 m). The ODOM-line path is reported separately.

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "semnav/io/carmen_log.h"

namespace semnav::io {

struct LogInfo {
  std::string path;
  std::map<std::string, std::int64_t, std::less<>> line_counts;  // per line type
  std::int64_t comment_lines = 0;
  std::int64_t unknown_lines = 0;                                // lines of types not parsed
  std::map<std::size_t, std::int64_t> beams_per_scan;            // beam count -> scans
  std::int64_t scans = 0;
  double flaser_range_max = 0.0;                                 // see CarmenReader
  bool has_time = false;
  double time_min = 0.0;                                         // seconds
  double time_max = 0.0;
  std::int64_t laser_time_backward_steps = 0;                    // timestamp decreases in file order
  std::int64_t odom_time_backward_steps = 0;
  double laser_odometry_path_m = 0.0;
  double odom_line_path_m = 0.0;
  std::int64_t no_return_readings = 0;                           // readings >= range_max

  double time_span() const { return has_time ? time_max - time_min : 0.0; }
  // Line types by descending count, ties by name (the README's order).
  std::vector<std::pair<std::string, std::int64_t>> SortedCounts() const;
};

// Reads the whole log. Throws SemnavError like CarmenReader.
LogInfo ComputeLogInfo(const std::filesystem::path& path, const CarmenReaderOptions& options = {});

// The text `semnav log-info` prints (several lines, ending in '\n').
std::string FormatLogInfo(const LogInfo& info);

}  // namespace semnav::io
