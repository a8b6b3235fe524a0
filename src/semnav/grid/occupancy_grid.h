#pragma once

// A 2D occupancy grid of log-odds cells whose bounds grow on demand.
//
// Each cell stores l = log(p / (1 - p)) of being occupied, updated by the inverse sensor model of a
// laser beam: l += hit_log_odds for the cell the beam ends in, l += miss_log_odds for the cells it
// crosses, clamped to [min_log_odds, max_log_odds] so the map can still change later (the classic
// occupancy-grid mapping of Moravec & Elfes, as used by GMapping and Cartographer). Cells never
// touched by a beam are "unknown".
//
// The grid is axis-aligned in the map frame: cell (x, y) covers
// [origin + (x, y) r, origin + (x + 1, y + 1) r), indices by floor (core/grid_index.h).

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "semnav/core/error.h"
#include "semnav/core/grid_index.h"
#include "semnav/messages/occupancy_grid.h"

namespace semnav::grid {

struct OccupancyGridOptions {
  // Cell size in metres.
  double resolution = 0.05;
  // Log-odds added to the cell a beam ends in: log(0.7 / 0.3), an inverse sensor model P(hit) = 0.7.
  float hit_log_odds = 0.847f;
  // Log-odds added to each cell a beam crosses: log(0.4 / 0.6), P(free | crossed) = 0.6.
  float miss_log_odds = -0.405f;
  // Clamp, so a cell can still change after many consistent updates (p in [0.12, 0.971]).
  float min_log_odds = -2.0f;
  float max_log_odds = 3.5f;
  // Export thresholds on the occupancy probability (map_saver's defaults).
  double occupied_threshold = 0.65;
  double free_threshold = 0.196;
  // When the grid grows it adds at least this many cells on the side that grows, so growing one
  // scan at a time stays amortised O(1) per cell.
  int growth_margin_cells = 64;

  Status Validate() const;
};

enum class CellState : std::uint8_t { kUnknown, kFree, kOccupied };

class OccupancyGrid {
 public:
  // An empty grid (no cells). `options` must be valid (checked).
  explicit OccupancyGrid(const OccupancyGridOptions& options);
  // A grid of width x height unknown cells whose cell (0, 0) has its lower-left corner at `origin`.
  OccupancyGrid(const OccupancyGridOptions& options, const Eigen::Vector2d& origin, int width, int height);

  // From a nav_msgs/OccupancyGrid: -1 -> unknown, otherwise the value as a probability in percent.
  // Fails for a rotated origin (semnav grids are axis-aligned).
  static Result<OccupancyGrid> FromMessage(const msg::OccupancyGrid& message, const OccupancyGridOptions& options);
  // Trinary export with the options' thresholds: 100 occupied, 0 free, -1 unknown.
  msg::OccupancyGrid ToMessage() const;

  const OccupancyGridOptions& options() const { return options_; }
  double resolution() const { return options_.resolution; }
  const Eigen::Vector2d& origin() const { return origin_; }
  int width() const { return width_; }
  int height() const { return height_; }
  // World extent of the grid: lower-left and upper-right corners.
  Eigen::Vector2d min_corner() const { return origin_; }
  Eigen::Vector2d max_corner() const { return origin_ + resolution() * Eigen::Vector2d(width_, height_); }

  CellIndex WorldToCell(const Eigen::Vector2d& p) const { return CellIndexFromWorld(p, origin_, resolution()); }
  Eigen::Vector2d CellCenter(const CellIndex& cell) const { return CellCenterToWorld(cell, origin_, resolution()); }
  bool Contains(const CellIndex& cell) const {
    return cell.x >= 0 && cell.y >= 0 && cell.x < width_ && cell.y < height_;
  }

  // Grows the grid (keeping every cell's value) until it covers the box [min, max].
  void EnsureContains(const Eigen::Vector2d& min, const Eigen::Vector2d& max);

  bool IsKnown(const CellIndex& cell) const { return Contains(cell) && known_[Index(cell)] != 0; }
  // Log-odds of a cell; 0 (p = 0.5) for unknown cells and cells outside the grid.
  float LogOdds(const CellIndex& cell) const { return Contains(cell) ? log_odds_[Index(cell)] : 0.0f; }
  double Probability(const CellIndex& cell) const;
  CellState State(const CellIndex& cell) const;

  // Adds `delta` to a cell inside the grid, clamped; marks it known.
  void Update(const CellIndex& cell, float delta);
  void ApplyHit(const CellIndex& cell) { Update(cell, options_.hit_log_odds); }
  void ApplyMiss(const CellIndex& cell) { Update(cell, options_.miss_log_odds); }
  // Update batches: within one batch (one scan) each cell is updated at most once, so a cell crossed
  // by many beams of a scan counts once, and a cell hit by any beam is not cleared by the same scan
  // (hits are applied first). BeginUpdateBatch() starts a new batch.
  void BeginUpdateBatch() { ++batch_; }
  // Applies `delta` unless the cell was already updated in the current batch. Returns whether it did.
  bool UpdateOncePerBatch(const CellIndex& cell, float delta);
  // Sets a cell's log-odds directly (clamped), e.g. when loading a map.
  void SetLogOdds(const CellIndex& cell, float log_odds);

  // Counts of cells per exported state.
  struct Counts {
    std::size_t free = 0;
    std::size_t occupied = 0;
    std::size_t unknown = 0;
  };
  Counts CountStates() const;

 private:
  std::size_t Index(const CellIndex& cell) const {
    return static_cast<std::size_t>(cell.y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(cell.x);
  }
  void Resize(const CellIndex& new_min, int new_width, int new_height);

  OccupancyGridOptions options_;
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
  int width_ = 0;
  int height_ = 0;
  std::vector<float> log_odds_;
  std::vector<std::uint8_t> known_;
  std::vector<std::uint32_t> batch_stamp_;  // the batch that last updated each cell
  std::uint32_t batch_ = 0;
};

}  // namespace semnav::grid
