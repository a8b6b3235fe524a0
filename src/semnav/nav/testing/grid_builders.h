#pragma once

// Hand-made occupancy grids for nav tests.

#include <random>
#include <string>
#include <vector>

#include "semnav/grid/occupancy_grid.h"

namespace semnav::nav::testing {

// A grid drawn as text: '#' occupied, '.' free, '?' unknown. The first string is the top row
// (highest y), so the picture reads like a map with north up. Origin (0, 0).
grid::OccupancyGrid GridFromAscii(const std::vector<std::string>& rows, double resolution);

// A width x height free grid with a closed border wall.
grid::OccupancyGrid EmptyRoom(int width, int height, double resolution);

// Marks the cells of the world box [min, max] occupied (or free).
void FillBox(grid::OccupancyGrid& grid, const Eigen::Vector2d& min, const Eigen::Vector2d& max, bool occupied = true);

// A free grid with a border wall and random occupied cells (probability `density` each).
grid::OccupancyGrid RandomGrid(int width, int height, double density, double resolution, std::mt19937& rng);

}  // namespace semnav::nav::testing
