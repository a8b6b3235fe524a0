#include "semnav/grid/scan_insertion.h"

#include <cmath>
#include <limits>
#include <vector>

namespace semnav::grid {

std::optional<BeamEnd> BeamEndPoint(const msg::LaserScan& scan, std::size_t i, const Pose2& T_map_laser,
                                    const ScanInsertionOptions& options) {
  const float r = scan.ranges[i];
  if (!std::isfinite(r) || r < scan.range_min) return std::nullopt;
  const bool no_return = r >= scan.range_max || r > options.max_hit_range;
  if (no_return && options.no_return_clear_distance <= 0.0) return std::nullopt;
  const double length = no_return ? std::min<double>(r, options.no_return_clear_distance) : r;
  const double angle = T_map_laser.theta() + scan.BeamAngle(i);  // seed 000 eq. 5
  return BeamEnd{T_map_laser.translation() + length * Eigen::Vector2d(std::cos(angle), std::sin(angle)), !no_return};
}

ScanInsertionStats InsertScan(const msg::LaserScan& scan, const Pose2& T_map_laser,
                              const ScanInsertionOptions& options, OccupancyGrid* grid) {
  ScanInsertionStats stats;
  std::vector<BeamEnd> beams;
  beams.reserve(scan.ranges.size());
  const Eigen::Vector2d sensor = T_map_laser.translation();
  Eigen::Vector2d lo = sensor;
  Eigen::Vector2d hi = sensor;
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    const std::optional<BeamEnd> beam = BeamEndPoint(scan, i, T_map_laser, options);
    if (!beam) {
      ++stats.skipped;
      continue;
    }
    beams.push_back(*beam);
    lo = lo.cwiseMin(beam->end);
    hi = hi.cwiseMax(beam->end);
  }
  if (beams.empty()) return stats;
  if (options.grow_grid) grid->EnsureContains(lo, hi);
  // One batch per scan: hits first, so a wall cell grazed by a neighbouring beam stays occupied.
  grid->BeginUpdateBatch();
  for (const BeamEnd& beam : beams) {
    if (!beam.hit) continue;
    const CellIndex end_cell = grid->WorldToCell(beam.end);
    if (grid->Contains(end_cell)) grid->UpdateOncePerBatch(end_cell, grid->options().hit_log_odds);
    ++stats.hits;
  }
  const float miss = grid->options().miss_log_odds;
  for (const BeamEnd& beam : beams) {
    TraverseRay(sensor, beam.end, grid->origin(), grid->resolution(), [&](const CellIndex& cell) {
      if (grid->Contains(cell)) grid->UpdateOncePerBatch(cell, miss);
    });
    if (!beam.hit) {
      // A no-return beam frees its last cell too: nothing was there up to the clearing limit.
      const CellIndex end_cell = grid->WorldToCell(beam.end);
      if (grid->Contains(end_cell)) grid->UpdateOncePerBatch(end_cell, miss);
      ++stats.cleared;
    }
  }
  return stats;
}

}  // namespace semnav::grid
