#include "semnav/grid/scan_insertion.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace semnav::grid {
namespace {

// A scan taken from (0, 0) inside a square room whose walls are the lines x = +-h, y = +-h.
msg::LaserScan SquareRoomScan(double half_size, int beams) {
  msg::LaserScan scan;
  scan.angle_min = static_cast<float>(-kPi);
  scan.angle_increment = static_cast<float>(2.0 * kPi / beams);
  scan.angle_max = static_cast<float>(scan.angle_min + (beams - 1) * scan.angle_increment);
  scan.range_min = 0.1f;
  scan.range_max = 30.0f;
  for (int i = 0; i < beams; ++i) {
    const double a = scan.BeamAngle(static_cast<std::size_t>(i));
    const double c = std::abs(std::cos(a));
    const double s = std::abs(std::sin(a));
    scan.ranges.push_back(static_cast<float>(half_size / std::max(c, s)));
  }
  return scan;
}

TEST(ScanInsertion, SquareRoomGivesOccupiedRingAndFreeInterior) {
  OccupancyGridOptions options;
  options.resolution = 0.1;
  OccupancyGrid grid(options);
  // Walls at +-1.95 m lie mid-cell: the ring is the cells [-2.0, -1.9) and [1.9, 2.0) (indices -20, 19
  // in a grid anchored at 0).
  const msg::LaserScan scan = SquareRoomScan(1.95, 3600);
  for (int i = 0; i < 6; ++i) InsertScan(scan, Pose2(0.0, 0.0, 0.0), ScanInsertionOptions{}, &grid);
  int checked = 0;
  for (int gx = -21; gx <= 20; ++gx) {
    for (int gy = -21; gy <= 20; ++gy) {
      const CellIndex cell = grid.WorldToCell(Eigen::Vector2d((gx + 0.5) * 0.1, (gy + 0.5) * 0.1));
      const bool inside_ring = gx >= -20 && gx <= 19 && gy >= -20 && gy <= 19;
      const bool on_ring = inside_ring && (gx == -20 || gx == 19 || gy == -20 || gy == 19);
      const CellState expected = on_ring ? CellState::kOccupied : inside_ring ? CellState::kFree : CellState::kUnknown;
      EXPECT_EQ(grid.State(cell), expected) << "cell " << gx << ", " << gy;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 42 * 42);
  const auto counts = grid.CountStates();
  EXPECT_EQ(counts.occupied, 4u * 39u);
  EXPECT_EQ(counts.free, 38u * 38u);
}

TEST(ScanInsertion, NoReturnClearsUpToLimitAndNeverMarks) {
  OccupancyGridOptions options;
  options.resolution = 0.1;
  OccupancyGrid grid(options);
  msg::LaserScan scan;
  scan.angle_min = 0.0f;
  scan.angle_increment = 0.01f;
  scan.range_min = 0.1f;
  scan.range_max = 8.0f;
  scan.ranges = {8.0f, std::nanf(""), 0.05f};
  ScanInsertionOptions insertion;
  insertion.no_return_clear_distance = 3.0;
  const auto stats = InsertScan(scan, Pose2(0.05, 0.05, 0.0), insertion, &grid);
  EXPECT_EQ(stats.cleared, 1);
  EXPECT_EQ(stats.skipped, 2);
  EXPECT_EQ(stats.hits, 0);
  EXPECT_EQ(grid.CountStates().occupied, 0u);
  // Cells along +x up to 3 m were updated once (known, p = 0.4), beyond that nothing.
  EXPECT_TRUE(grid.IsKnown(grid.WorldToCell({2.95, 0.05})));
  EXPECT_FALSE(grid.IsKnown(grid.WorldToCell({3.15, 0.05})));
  EXPECT_NEAR(grid.LogOdds(grid.WorldToCell({1.05, 0.05})), options.miss_log_odds, 1e-6);
}

TEST(TraverseRay, VisitsEachCellOnceExcludingEndCell) {
  std::vector<CellIndex> cells;
  TraverseRay({0.05, 0.05}, {0.35, 0.25}, {0.0, 0.0}, 0.1, [&](const CellIndex& c) { cells.push_back(c); });
  ASSERT_FALSE(cells.empty());
  EXPECT_EQ(cells.front(), (CellIndex{0, 0}));
  std::set<CellIndex> unique(cells.begin(), cells.end());
  EXPECT_EQ(unique.size(), cells.size());
  EXPECT_EQ(unique.count(CellIndex{3, 2}), 0u);
  // Consecutive cells are 4-neighbours: the traversal does not skip cells.
  for (std::size_t i = 1; i < cells.size(); ++i) {
    EXPECT_EQ(std::abs(cells[i].x - cells[i - 1].x) + std::abs(cells[i].y - cells[i - 1].y), 1);
  }
  // 3 x-borders and 2 y-borders crossed: 5 cells before the end cell.
  EXPECT_EQ(cells.size(), 5u);
}

TEST(TraverseRay, NegativeCoordinatesUseFloor) {
  std::vector<CellIndex> cells;
  TraverseRay({-0.05, 0.05}, {-0.35, 0.05}, {0.0, 0.0}, 0.1, [&](const CellIndex& c) { cells.push_back(c); });
  EXPECT_EQ(cells, (std::vector<CellIndex>{{-1, 0}, {-2, 0}, {-3, 0}}));
}

}  // namespace
}  // namespace semnav::grid
