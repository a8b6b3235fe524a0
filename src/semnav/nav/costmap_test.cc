#include "semnav/nav/costmap.h"

#include <gtest/gtest.h>

#include <cmath>

#include "semnav/nav/testing/grid_builders.h"

namespace semnav::nav {
namespace {

TEST(Costmap, Nav2CostModel) {
  CostmapOptions o;  // r = 0.2, inflation 0.55, k = 10
  EXPECT_EQ(Costmap::CostForDistance(0.0, o), kLethalCost);
  EXPECT_EQ(Costmap::CostForDistance(0.1, o), kInscribedCost);
  EXPECT_EQ(Costmap::CostForDistance(0.2, o), 252);  // exactly one radius away: touching, not overlapping
  EXPECT_EQ(Costmap::CostForDistance(0.3, o), static_cast<std::uint8_t>(252.0 * std::exp(-1.0)));  // 92
  EXPECT_EQ(Costmap::CostForDistance(0.55, o), static_cast<std::uint8_t>(252.0 * std::exp(-3.5)));
  EXPECT_EQ(Costmap::CostForDistance(0.56, o), kFreeCost);
}

TEST(Costmap, InflatesFromTheExactDistanceTransform) {
  // One obstacle cell in a 41 x 41 free grid at 5 cm, no border wall.
  std::vector<std::string> rows(41, std::string(41, '.'));
  rows[20][20] = '#';
  const Costmap costmap(testing::GridFromAscii(rows, 0.05), CostmapOptions{});
  EXPECT_EQ(costmap.Cost({20, 20}), kLethalCost);
  EXPECT_EQ(costmap.Cost({22, 20}), kInscribedCost);  // 0.10 m
  // (26, 28): distance sqrt(6^2 + 8^2) cells = 0.5 m exactly (a chamfer transform would be off).
  EXPECT_NEAR(costmap.DistanceToObstacle({26, 28}), 0.5, 1e-5);
  EXPECT_EQ(costmap.Cost({26, 28}), static_cast<std::uint8_t>(252.0 * std::exp(-10.0 * 0.3)));
  EXPECT_EQ(costmap.Cost({0, 0}), kFreeCost);  // 1.41 m away
  EXPECT_EQ(costmap.Cost({-1, 0}), kLethalCost);  // outside
  EXPECT_FALSE(costmap.IsTraversable({23, 20}));  // 0.15 m
  EXPECT_TRUE(costmap.IsTraversable({24, 20}));   // 0.20 m
}

TEST(Costmap, UnknownSpacePolicy) {
  const std::vector<std::string> rows = {
      "..........",
      "....??....",
      "..........",
  };
  const grid::OccupancyGrid grid = testing::GridFromAscii(rows, 0.05);
  CostmapOptions lethal;
  const Costmap a(grid, lethal);
  EXPECT_EQ(a.Cost({4, 1}), kLethalCost);
  EXPECT_EQ(a.Cost({3, 1}), kInscribedCost);  // inflated like a wall
  EXPECT_TRUE(a.IsUnknown({4, 1}));
  CostmapOptions penalised;
  penalised.unknown_policy = UnknownSpacePolicy::kCost;
  penalised.unknown_cost = 120;
  const Costmap b(grid, penalised);
  EXPECT_EQ(b.Cost({4, 1}), 120);
  EXPECT_EQ(b.Cost({3, 1}), kFreeCost);  // not inflated
  EXPECT_TRUE(b.IsTraversable({4, 1}));
}

TEST(Costmap, OptionsValidate) {
  CostmapOptions o;
  EXPECT_TRUE(o.Validate().ok());
  o.inflation_radius = 0.1;
  EXPECT_EQ(o.Validate().error().field, "inflation_radius");
  o = CostmapOptions{};
  o.unknown_cost = 253;
  EXPECT_EQ(o.Validate().error().field, "unknown_cost");
}

}  // namespace
}  // namespace semnav::nav
