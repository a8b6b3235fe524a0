#pragma once

// Ray casting of a laser scan into an occupancy grid (seed 000 eq. 5): beam i of a scan taken at
// T_map_laser = (x_t, y_t, theta_t) ends at
//   [x, y] = [x_t, y_t] + z_i [cos(theta_t + eps_i), sin(theta_t + eps_i)],
// every cell the beam crosses gets a miss update, the cell it ends in a hit update. Each cell is
// updated at most once per scan (so at most once per beam), and hits win over misses within a scan
// (Cartographer's rule), which keeps thin walls seen at grazing angles. Readings with no return (>= range_max) clear
// free space up to a limit and never mark; invalid readings (NaN, below range_min) are skipped.

#include <Eigen/Core>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <optional>

#include "semnav/core/pose2.h"
#include "semnav/grid/occupancy_grid.h"
#include "semnav/messages/laser_scan.h"

namespace semnav::grid {

struct ScanInsertionOptions {
  // No-return readings clear free space along the beam up to this distance (m); 0 disables.
  double no_return_clear_distance = 5.0;
  // Hits farther than this are treated as no-return (long readings are noisy and smear walls).
  double max_hit_range = 40.0;
  // Grow the grid to cover the scan. false: cells outside the grid's bounds are skipped, so a large
  // map can be built tile by tile (every cell gets the same updates in the same order either way).
  bool grow_grid = true;
};

struct ScanInsertionStats {
  int hits = 0;           // beams that marked an occupied cell
  int cleared = 0;        // no-return beams that only cleared space
  int skipped = 0;        // invalid readings
};

// Where beam `i` of `scan` taken at T_map_laser ends under the rules above (seed 000 eq. 5), shared by
// every map builder so they agree on validity, no-return and clearing: nullopt for an invalid
// reading or a no-return one when clearing is off; `hit` false for a no-return beam, whose end is
// the clearing limit.
struct BeamEnd {
  Eigen::Vector2d end;
  bool hit = false;
};
std::optional<BeamEnd> BeamEndPoint(const msg::LaserScan& scan, std::size_t i, const Pose2& T_map_laser,
                                    const ScanInsertionOptions& options);

ScanInsertionStats InsertScan(const msg::LaserScan& scan, const Pose2& T_map_laser,
                              const ScanInsertionOptions& options, OccupancyGrid* grid);

// Visits, in order, every cell the segment from `start` to `end` passes through (Amanatides & Woo's
// exact traversal), excluding the cell that contains `end`. Coordinates are in the grid's world
// frame; cells may lie outside the grid's current bounds. A template (not std::function): it runs for
// every cell of every beam of every particle's map, and the call through std::function cost 20 % of
// the particle filter's time (perf on aces).
template <typename Visit>
void TraverseRay(const Eigen::Vector2d& start, const Eigen::Vector2d& end, const Eigen::Vector2d& origin,
                 double resolution, Visit&& visit) {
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

}  // namespace semnav::grid
