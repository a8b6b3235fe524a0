#include "semnav/grid/distance_transform.h"

#include <limits>
#include <opencv2/imgproc.hpp>

namespace semnav::grid {

cv::Mat EuclideanDistanceTransform(const cv::Mat& obstacles, double resolution) {
  SEMNAV_CHECK(obstacles.type() == CV_8UC1, "obstacle mask must be CV_8UC1");
  cv::Mat distance;
  if (obstacles.empty()) return cv::Mat(obstacles.size(), CV_32FC1);
  if (cv::countNonZero(obstacles) == 0) {
    return cv::Mat(obstacles.size(), CV_32FC1, cv::Scalar(std::numeric_limits<float>::infinity()));
  }
  // distanceTransform measures the distance to the nearest zero pixel: obstacles must be zero.
  cv::Mat free_space;
  cv::compare(obstacles, 0, free_space, cv::CMP_EQ);
  cv::distanceTransform(free_space, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  distance *= resolution;
  return distance;
}

cv::Mat ObstacleMask(const OccupancyGrid& grid, bool unknown_is_obstacle) {
  cv::Mat mask(grid.height(), grid.width(), CV_8UC1, cv::Scalar(0));
  for (int y = 0; y < grid.height(); ++y) {
    auto* row = mask.ptr<std::uint8_t>(y);
    for (int x = 0; x < grid.width(); ++x) {
      const CellState state = grid.State({x, y});
      if (state == CellState::kOccupied || (unknown_is_obstacle && state == CellState::kUnknown)) row[x] = 255;
    }
  }
  return mask;
}

}  // namespace semnav::grid
