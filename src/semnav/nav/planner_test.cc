// One test battery run against every registered planner (Sophus' LieGroupTests<G> habit).

#include "semnav/nav/planner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "semnav/nav/cost_field.h"
#include "semnav/nav/path_smoothing.h"
#include "semnav/nav/testing/grid_builders.h"

namespace semnav::nav {
namespace {

CostmapOptions SmallRobot() {
  CostmapOptions o;
  o.inscribed_radius = 0.0;   // a point robot: only lethal cells block, so tests can draw mazes
  o.inflation_radius = 0.15;
  return o;
}

// Recomputes the cost of a cell path in the documented edge model and checks it is a valid walk.
double CheckedPathCost(const Costmap& costmap, const std::vector<CellIndex>& cells, double w) {
  double cost = 0.0;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    EXPECT_TRUE(costmap.IsTraversable(cells[i]));
    if (i == 0) continue;
    const int dx = std::abs(cells[i].x - cells[i - 1].x);
    const int dy = std::abs(cells[i].y - cells[i - 1].y);
    EXPECT_TRUE(dx <= 1 && dy <= 1 && dx + dy > 0);
    const double step = costmap.resolution() * (dx + dy == 2 ? std::sqrt(2.0) : 1.0);
    cost += StepCost(step, costmap.Cost(cells[i - 1]), costmap.Cost(cells[i]), w);
  }
  return cost;
}

class PlannerBattery : public ::testing::TestWithParam<std::string> {
 protected:
  std::unique_ptr<Planner> Make(double w = 1.0) {
    PlannerOptions options;
    options.cost_weight = w;
    return MakePlanner(GetParam(), options).ValueOrThrow();
  }
};

TEST_P(PlannerBattery, StraightLineInOpenSpace) {
  const Costmap costmap(testing::EmptyRoom(60, 20, 0.1), SmallRobot());
  const auto path = Make()->Plan(costmap, Pose2(1.05, 1.05, 0), Pose2(4.05, 1.05, 0));
  ASSERT_TRUE(path.ok()) << path.error().ToString();
  EXPECT_NEAR(path->cost, 3.0, 1e-9);  // 30 free steps of 0.1 m
  EXPECT_EQ(path->cells.size(), 31u);
  EXPECT_NEAR(path->length_m, 3.0, 1e-9);
}

TEST_P(PlannerBattery, GoesThroughTheOnlyGap) {
  const std::vector<std::string> rows = {
      "##########",
      "#...#....#",
      "#...#....#",
      "#........#",
      "##########",
  };
  const Costmap costmap(testing::GridFromAscii(rows, 1.0), SmallRobot());
  const auto path = Make(0.0)->Plan(costmap, Pose2(1.5, 3.5, 0), Pose2(8.5, 3.5, 0));
  ASSERT_TRUE(path.ok());
  // (1,3) two diagonals down to (3,1), two steps under the wall to (5,1), two diagonals up to (7,3),
  // one step to (8,3): 3 + 4 sqrt 2.
  EXPECT_NEAR(path->cost, 3.0 + 4.0 * std::sqrt(2.0), 1e-9);
  bool through_gap = false;
  for (const CellIndex& c : path->cells) through_gap |= (c.x == 4 && c.y == 1);
  EXPECT_TRUE(through_gap);
}

TEST_P(PlannerBattery, MatchesDijkstraCostOnRandomGrids) {
  std::mt19937 rng(7);
  const auto planner = Make(2.0);
  int compared = 0;
  for (int trial = 0; trial < 30; ++trial) {
    const Costmap costmap(testing::RandomGrid(50, 40, 0.25, 0.05, rng), SmallRobot());
    std::uniform_real_distribution<double> ux(0.05, 2.45), uy(0.05, 1.95);
    const Pose2 start(ux(rng), uy(rng), 0);
    const Pose2 goal(ux(rng), uy(rng), 0);
    const auto field = CostField::Compute(costmap, start, PlannerOptions{2.0});
    const auto path = planner->Plan(costmap, start, goal);
    if (!field.ok()) {
      EXPECT_EQ(path.error().code, ErrorCode::kStartOccupied);
      continue;
    }
    const CellIndex g = costmap.WorldToCell(goal.translation());
    if (!costmap.IsTraversable(g)) {
      EXPECT_EQ(path.error().code, ErrorCode::kGoalUnreachable);
    } else if (!field->Reachable(g)) {
      EXPECT_EQ(path.error().code, ErrorCode::kNoPath);
    } else {
      ASSERT_TRUE(path.ok()) << path.error().ToString();
      EXPECT_NEAR(path->cost, field->Cost(g), 1e-9);
      EXPECT_NEAR(CheckedPathCost(costmap, path->cells, 2.0), path->cost, 1e-9);
      ++compared;
    }
  }
  EXPECT_GT(compared, 5);
}

TEST_P(PlannerBattery, TypedFailures) {
  const std::vector<std::string> rows = {
      "#########",
      "#...#...#",
      "#...#...#",
      "#########",
  };
  const Costmap costmap(testing::GridFromAscii(rows, 1.0), SmallRobot());
  const auto planner = Make();
  const auto start_in_wall = planner->Plan(costmap, Pose2(0.5, 1.5, 0), Pose2(2.5, 1.5, 0));
  EXPECT_EQ(start_in_wall.error().code, ErrorCode::kStartOccupied);
  EXPECT_NE(start_in_wall.error().message.find("start (0.50, 1.50) is on an obstacle"), std::string::npos)
      << start_in_wall.error().message;
  const auto goal_in_wall = planner->Plan(costmap, Pose2(1.5, 1.5, 0), Pose2(4.5, 1.5, 0));
  EXPECT_EQ(goal_in_wall.error().code, ErrorCode::kGoalUnreachable);
  const auto goal_outside = planner->Plan(costmap, Pose2(1.5, 1.5, 0), Pose2(40, 1.5, 0));
  EXPECT_NE(goal_outside.error().message.find("outside the map"), std::string::npos);
  const auto disconnected = planner->Plan(costmap, Pose2(1.5, 1.5, 0), Pose2(6.5, 1.5, 0));
  EXPECT_EQ(disconnected.error().code, ErrorCode::kNoPath);
  EXPECT_NE(disconnected.error().message.find("no path"), std::string::npos);
}

TEST_P(PlannerBattery, SmoothedPathIsFreeAndNoDearer) {
  std::mt19937 rng(11);
  const auto planner = Make();
  for (int trial = 0; trial < 10; ++trial) {
    const Costmap costmap(testing::RandomGrid(60, 60, 0.08, 0.05, rng), CostmapOptions{});
    const auto path = planner->Plan(costmap, Pose2(0.3, 0.3, 0), Pose2(2.7, 2.7, 0));
    if (!path.ok()) continue;
    const Path smooth = SmoothPath(costmap, *path, PathSmoothingOptions{});
    std::vector<Eigen::Vector2d> raw_points, points;
    for (const Pose2& p : path->poses) raw_points.push_back(p.translation());
    for (const Pose2& p : smooth.poses) points.push_back(p.translation());
    for (std::size_t i = 1; i < points.size(); ++i) EXPECT_TRUE(SegmentIsFree(costmap, points[i - 1], points[i]));
    EXPECT_LE(smooth.cost, ContinuousPathCost(costmap, raw_points, 1.0) + 1e-9);
    EXPECT_LE(smooth.poses.size(), path->poses.size());
    EXPECT_LE(smooth.length_m, path->length_m + 1e-9);
  }
}

TEST_P(PlannerBattery, SmoothingStraightensOpenSpace) {
  const Costmap costmap(testing::EmptyRoom(100, 100, 0.05), CostmapOptions{});
  const auto path = Make()->Plan(costmap, Pose2(1.0, 1.0, 0), Pose2(4.0, 2.0, 0.5));
  ASSERT_TRUE(path.ok());
  const Path smooth = SmoothPath(costmap, *path, PathSmoothingOptions{});
  ASSERT_EQ(smooth.poses.size(), 2u);
  EXPECT_NEAR(smooth.length_m, std::hypot(3.0, 1.0), 1e-9);
  EXPECT_NEAR(smooth.poses.back().theta(), 0.5, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(AllPlanners, PlannerBattery, ::testing::ValuesIn(PlannerNames()),
                         [](const auto& info) { return info.param; });

TEST(PlannerRegistry, UnknownNameListsKnownOnes) {
  const auto planner = MakePlanner("rrt", PlannerOptions{});
  ASSERT_FALSE(planner.ok());
  EXPECT_NE(planner.error().message.find("astar, dijkstra"), std::string::npos);
}

}  // namespace
}  // namespace semnav::nav
