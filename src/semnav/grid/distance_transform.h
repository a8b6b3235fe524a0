#pragma once

// Exact Euclidean distance transform of an obstacle mask, for inflation (nav) and likelihood fields
// (slam). Uses OpenCV's cv::distanceTransform with DIST_L2 + DIST_MASK_PRECISE, which is the exact
// linear-time algorithm of Felzenszwalb & Huttenlocher (not the 3x3/5x5 chamfer approximation).

#include <opencv2/core.hpp>

#include "semnav/grid/occupancy_grid.h"

namespace semnav::grid {

// `obstacles`: CV_8UC1, non-zero = obstacle. Returns CV_32FC1, the distance in metres from each cell
// centre to the nearest obstacle cell centre (0 on obstacles); +infinity everywhere when the mask has
// no obstacle.
cv::Mat EuclideanDistanceTransform(const cv::Mat& obstacles, double resolution);

// CV_8UC1 mask of a grid, row y = grid row y (not flipped): 255 where the cell is occupied (and,
// when `unknown_is_obstacle`, where it is unknown), 0 elsewhere.
cv::Mat ObstacleMask(const OccupancyGrid& grid, bool unknown_is_obstacle = false);

// Distance (m) from every cell to the nearest occupied cell.
inline cv::Mat DistanceToOccupied(const OccupancyGrid& grid) {
  return EuclideanDistanceTransform(ObstacleMask(grid), grid.resolution());
}

}  // namespace semnav::grid
