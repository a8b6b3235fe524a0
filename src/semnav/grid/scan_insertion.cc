#include "semnav/grid/scan_insertion.h"

#include <cmath>
#include <limits>
#include <vector>

namespace semnav::grid {

void TraverseRay(const Eigen::Vector2d& start, const Eigen::Vector2d& end, const Eigen::Vector2d& origin,
                 double resolution, const std::function<void(const CellIndex&)>& visit) {
  // Work in cell units: cell (i, j) is the unit square [i, i + 1) x [j, j + 1).
  const Eigen::Vector2d a = (start - origin) / resolution;
  const Eigen::Vector2d b = (end - origin) / resolution;
  CellIndex cell{static_cast<int>(std::floor(a.x())), static_cast<int>(std::floor(a.y()))};
  const CellIndex last{static_cast<int>(std::floor(b.x())), static_cast<int>(std::floor(b.y()))};
  const Eigen::Vector2d d = b - a;
  const int step_x = d.x() > 0 ? 1 : (d.x() < 0 ? -1 : 0);
  const int step_y = d.y() > 0 ? 1 : (d.y() < 0 ? -1 : 0);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  // Parametric distance t in [0, 1] along the segment to the next vertical / horizontal cell border.
  double t_max_x = step_x == 0 ? kInf : ((step_x > 0 ? cell.x + 1.0 : cell.x) - a.x()) / d.x();
  double t_max_y = step_y == 0 ? kInf : ((step_y > 0 ? cell.y + 1.0 : cell.y) - a.y()) / d.y();
  const double t_delta_x = step_x == 0 ? kInf : std::abs(1.0 / d.x());
  const double t_delta_y = step_y == 0 ? kInf : std::abs(1.0 / d.y());
  // Bounded by the number of borders the segment can cross (guards against floating-point drift).
  const int max_steps = std::abs(last.x - cell.x) + std::abs(last.y - cell.y);
  for (int steps = 0; steps <= max_steps && !(cell == last); ++steps) {
    visit(cell);
    if (t_max_x < t_max_y) {
      cell.x += step_x;
      t_max_x += t_delta_x;
    } else {
      cell.y += step_y;
      t_max_y += t_delta_y;
    }
  }
}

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
