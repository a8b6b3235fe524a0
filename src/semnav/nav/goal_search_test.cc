#include "semnav/nav/goal_search.h"

#include <gtest/gtest.h>

#include <cmath>

#include "semnav/nav/testing/grid_builders.h"

namespace semnav::nav {
namespace {

// 10 cm cells; a table (cells x = 8..10, y = 4) in a room whose south wall (y = 2) has another room
// behind it (rows y = 0, 1).
const std::vector<std::string> kRoom = {
    "################",  // y = 9
    "#..............#",
    "#..............#",
    "#..............#",  // y = 6
    "#..............#",
    "#.......###....#",  // y = 4: the table
    "#..............#",
    "################",  // y = 2: wall
    "#..............#",
    "#..............#",  // y = 0
};

TEST(GoalSearch, NearestSafeCellAlongTheAxes) {
  const Costmap costmap(testing::GridFromAscii(kRoom, 0.1), CostmapOptions{});
  GoalSearchOptions options;
  options.safety_distance = 0.2;
  const Eigen::Vector2d table = costmap.CellCenter({9, 4});
  const auto candidates = FindGoalCandidates(costmap, table, 0.0, options);
  ASSERT_TRUE(candidates.ok()) << candidates.error().ToString();
  // +e_y: (9,5) is 0.1 m from the table, (9,6) 0.2 m: the goal. +-e_x: 0.2 m past the table's ends.
  // -e_y is blocked by the wall (without that rule it would give (9,0) in the other room).
  ASSERT_EQ(candidates->size(), 3u);
  const GoalCandidate& goal = candidates->front();
  EXPECT_EQ(goal.cell, (CellIndex{9, 6}));
  EXPECT_EQ(goal.method, "axis +e_y");
  EXPECT_NEAR(goal.distance_to_object, 0.2, 1e-9);
  EXPECT_NEAR(goal.pose.theta(), -kPi / 2.0, 1e-9);  // facing the table
  EXPECT_EQ((*candidates)[1].cell, (CellIndex{12, 4}));
  EXPECT_EQ((*candidates)[2].cell, (CellIndex{6, 4}));
  for (const GoalCandidate& c : *candidates) EXPECT_GE(costmap.DistanceToObstacle(c.cell), 0.2 - 1e-9);
}

TEST(GoalSearch, AxesFollowTheObjectYaw) {
  const Costmap costmap(testing::GridFromAscii(kRoom, 0.1), CostmapOptions{});
  // Rotated by 90 degrees the same four directions are searched: same goal, now "-e_x".
  const auto goal = FindGoal(costmap, costmap.CellCenter({9, 4}), -kPi / 2.0, GoalSearchOptions{});
  ASSERT_TRUE(goal.ok());
  EXPECT_EQ(goal->cell, (CellIndex{9, 6}));
  EXPECT_EQ(goal->method, "axis -e_x");
}

TEST(GoalSearch, RingSearchWhenEveryAxisIsBlocked) {
  std::vector<std::string> rows(12, "#..........#");
  rows.front() = rows.back() = "############";
  auto put = [&rows](int x, int y) { rows[static_cast<std::size_t>(11 - y)][static_cast<std::size_t>(x)] = '#'; };
  put(5, 5);                                       // the object
  put(5, 7), put(5, 3), put(7, 5), put(3, 5);      // obstacles on its four axes
  const Costmap costmap(testing::GridFromAscii(rows, 0.1), CostmapOptions{});
  const auto goal = FindGoal(costmap, costmap.CellCenter({5, 5}), 0.0, GoalSearchOptions{});
  ASSERT_TRUE(goal.ok()) << goal.error().ToString();
  EXPECT_EQ(goal->method, "ring");
  // The nearest cells 0.2 m from every obstacle are the diagonal ones, 0.2 sqrt 2 from the object.
  EXPECT_NEAR(goal->distance_to_object, 0.2 * std::sqrt(2.0), 1e-9);
  EXPECT_EQ(std::abs(goal->cell.x - 5), 2);
  EXPECT_EQ(std::abs(goal->cell.y - 5), 2);
}

TEST(GoalSearch, SaysSoWhenNothingIsReachable) {
  const Costmap costmap(testing::GridFromAscii(kRoom, 0.1), CostmapOptions{});
  const auto goal = FindGoal(costmap, costmap.CellCenter({9, 4}), 0.0, GoalSearchOptions{},
                             [](const CellIndex&) { return false; });
  ASSERT_FALSE(goal.ok());
  EXPECT_EQ(goal.error().code, ErrorCode::kGoalUnreachable);
  EXPECT_NE(goal.error().message.find("ring search"), std::string::npos);
}

TEST(GoalSearch, LargerSafetyDistanceMovesTheGoalOut) {
  const Costmap costmap(testing::GridFromAscii(kRoom, 0.1), CostmapOptions{});
  GoalSearchOptions options;
  options.safety_distance = 0.3;
  const auto goal = FindGoal(costmap, costmap.CellCenter({9, 4}), 0.0, options);
  ASSERT_TRUE(goal.ok());
  // Every axis fails at 0.3 m: +e_y's (9,7) is 0.2 m from the north wall, +e_x's (13,4) 0.2 m from the
  // east wall, -e_x's (5,4) 0.2 m from the south wall. The ring search's nearest cell is (5,5): 0.32 m
  // from the table's end, 0.3 m from the south wall, 0.41 m from the table's centre.
  EXPECT_EQ(goal->method, "ring");
  EXPECT_EQ(goal->cell, (CellIndex{5, 5}));
  EXPECT_NEAR(goal->distance_to_object, 0.1 * std::sqrt(17.0), 1e-9);
}

}  // namespace
}  // namespace semnav::nav
