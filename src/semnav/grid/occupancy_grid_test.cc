#include "semnav/grid/occupancy_grid.h"

#include <gtest/gtest.h>

#include "semnav/grid/distance_transform.h"

namespace semnav::grid {
namespace {

TEST(OccupancyGrid, GrowsKeepingValues) {
  OccupancyGridOptions options;
  options.resolution = 0.5;
  options.growth_margin_cells = 2;
  OccupancyGrid grid(options);
  grid.EnsureContains({0.2, 0.2}, {1.2, 1.2});
  const CellIndex a = grid.WorldToCell({0.7, 0.7});
  grid.ApplyHit(a);
  const float before = grid.LogOdds(a);
  grid.EnsureContains({-3.0, -3.0}, {5.0, 0.0});
  const CellIndex a_after = grid.WorldToCell({0.7, 0.7});
  EXPECT_FLOAT_EQ(grid.LogOdds(a_after), before);
  EXPECT_TRUE(grid.Contains(grid.WorldToCell({-3.0, -3.0})));
  EXPECT_TRUE(grid.Contains(grid.WorldToCell({5.0, 0.0})));
  EXPECT_EQ(grid.CountStates().occupied, 1u);
  // Origin stays on the resolution lattice.
  EXPECT_NEAR(std::fmod(std::abs(grid.origin().x()), 0.5), 0.0, 1e-9);
}

TEST(OccupancyGrid, LogOddsClampAndThresholds) {
  OccupancyGridOptions options;
  OccupancyGrid grid(options, {0.0, 0.0}, 2, 1);
  for (int i = 0; i < 100; ++i) grid.ApplyHit({0, 0});
  EXPECT_FLOAT_EQ(grid.LogOdds({0, 0}), options.max_log_odds);
  EXPECT_EQ(grid.State({0, 0}), CellState::kOccupied);
  grid.ApplyMiss({1, 0});
  EXPECT_EQ(grid.State({1, 0}), CellState::kUnknown);  // p = 0.4: between the thresholds
  for (int i = 0; i < 10; ++i) grid.ApplyMiss({1, 0});
  EXPECT_EQ(grid.State({1, 0}), CellState::kFree);
  const msg::OccupancyGrid message = grid.ToMessage();
  EXPECT_EQ(message.data, (std::vector<std::int8_t>{100, 0}));
  const auto back = OccupancyGrid::FromMessage(message, options);
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(back->ToMessage().data, message.data);
}

TEST(OccupancyGrid, OptionsValidateNameTheField) {
  OccupancyGridOptions options;
  options.resolution = -0.05;
  const Status status = options.Validate();
  ASSERT_FALSE(status.ok());
  EXPECT_EQ(status.error().field, "resolution");
}

TEST(DistanceTransform, ExactEuclideanAgainstBruteForce) {
  cv::Mat mask(37, 53, CV_8UC1, cv::Scalar(0));
  const std::vector<cv::Point> obstacles = {{3, 4}, {40, 30}, {20, 10}, {52, 0}};
  for (const auto& p : obstacles) mask.at<std::uint8_t>(p) = 255;
  const cv::Mat distance = EuclideanDistanceTransform(mask, 0.05);
  for (int y = 0; y < mask.rows; ++y) {
    for (int x = 0; x < mask.cols; ++x) {
      double best = 1e9;
      for (const auto& p : obstacles) best = std::min(best, std::hypot(x - p.x, y - p.y));
      ASSERT_NEAR(distance.at<float>(y, x), 0.05 * best, 1e-4) << x << ", " << y;
    }
  }
}

TEST(DistanceTransform, NoObstacleIsInfinite) {
  const cv::Mat distance = EuclideanDistanceTransform(cv::Mat(4, 4, CV_8UC1, cv::Scalar(0)), 0.1);
  EXPECT_TRUE(std::isinf(distance.at<float>(2, 2)));
}

}  // namespace
}  // namespace semnav::grid
