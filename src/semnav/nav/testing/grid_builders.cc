#include "semnav/nav/testing/grid_builders.h"

#include <cmath>

#include "semnav/core/error.h"

namespace semnav::nav::testing {
namespace {

void SetState(grid::OccupancyGrid& grid, const CellIndex& c, bool occupied) {
  grid.SetLogOdds(c, occupied ? grid.options().max_log_odds : grid.options().min_log_odds);
}

grid::OccupancyGridOptions Options(double resolution) {
  grid::OccupancyGridOptions options;
  options.resolution = resolution;
  return options;
}

}  // namespace

grid::OccupancyGrid GridFromAscii(const std::vector<std::string>& rows, double resolution) {
  SEMNAV_CHECK(!rows.empty(), "empty picture");
  const int height = static_cast<int>(rows.size());
  const int width = static_cast<int>(rows.front().size());
  grid::OccupancyGrid grid(Options(resolution), {0.0, 0.0}, width, height);
  for (int k = 0; k < height; ++k) {
    SEMNAV_CHECK(static_cast<int>(rows[static_cast<std::size_t>(k)].size()) == width, "ragged picture");
    for (int x = 0; x < width; ++x) {
      const char ch = rows[static_cast<std::size_t>(k)][static_cast<std::size_t>(x)];
      const CellIndex c{x, height - 1 - k};
      if (ch == '#') SetState(grid, c, true);
      else if (ch == '.') SetState(grid, c, false);
    }
  }
  return grid;
}

grid::OccupancyGrid EmptyRoom(int width, int height, double resolution) {
  grid::OccupancyGrid grid(Options(resolution), {0.0, 0.0}, width, height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      SetState(grid, {x, y}, x == 0 || y == 0 || x == width - 1 || y == height - 1);
    }
  }
  return grid;
}

void FillBox(grid::OccupancyGrid& grid, const Eigen::Vector2d& min, const Eigen::Vector2d& max, bool occupied) {
  const CellIndex lo = grid.WorldToCell(min);
  const CellIndex hi = grid.WorldToCell(max);
  for (int y = std::max(lo.y, 0); y <= std::min(hi.y, grid.height() - 1); ++y) {
    for (int x = std::max(lo.x, 0); x <= std::min(hi.x, grid.width() - 1); ++x) SetState(grid, {x, y}, occupied);
  }
}

grid::OccupancyGrid RandomGrid(int width, int height, double density, double resolution, std::mt19937& rng) {
  grid::OccupancyGrid grid = EmptyRoom(width, height, resolution);
  std::bernoulli_distribution occupied(density);
  for (int y = 1; y + 1 < height; ++y) {
    for (int x = 1; x + 1 < width; ++x) {
      if (occupied(rng)) SetState(grid, {x, y}, true);
    }
  }
  return grid;
}

}  // namespace semnav::nav::testing
