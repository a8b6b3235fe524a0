// Graph SLAM's pose graph edges (graph_slam.h): odometry edges, front-end edges shaped by the scan,
// and the path lengths that size the loop closure windows.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "semnav/slam/graph_slam.h"
#include "semnav/slam/internal/graph_slam_impl.h"
#include "semnav/slam/pose_graph.h"
#include "semnav/slam/scan_matcher.h"

namespace semnav::slam {
namespace {

// A straight corridor: walls at y = +-1.025 m (on the 5 cm cell centres) over x in [-9.975, 9.975].
LikelihoodField CorridorField() {
  grid::OccupancyGrid grid(grid::OccupancyGridOptions{}, Eigen::Vector2d(-10.0, -1.5), 400, 60);
  for (int i = 0; i < 400; ++i) {
    const double x = -9.975 + 0.05 * i;
    grid.SetLogOdds(grid.WorldToCell({x, -1.025}), 3.0f);
    grid.SetLogOdds(grid.WorldToCell({x, 1.025}), 3.0f);
  }
  return LikelihoodField::FromOccupancyGrid(grid, {});
}

// The corridor's walls seen from (0, 0, 0) out to 4 m either way: nothing in them fixes x.
std::vector<Eigen::Vector2d> CorridorPoints() {
  std::vector<Eigen::Vector2d> points;
  for (double x = -4.0; x <= 4.0; x += 0.1) {
    points.emplace_back(x, -1.025);
    points.emplace_back(x, 1.025);
  }
  return points;
}

PoseGraphEdge Edge(int a, int b, const Pose2& z, const Eigen::Matrix3d& information) {
  return {a, b, z, information, 0.0};
}

// Two nodes on the corridor's axis, each tied to a submap anchor S (fixed, at the origin) by the
// front end and to each other by the front end and by the odometry. The front end says the nodes are
// 1.0 m apart, the odometry 1.1 m. Along x the problem is linear; with information a on each
// submap -> node edge, f on the front-end node -> node edge and w on the odometry edge, least squares
// gives the nodes' separation s = (a + 2 f + 2.2 w) / (a + 2 f + 2 w) (S's edges pull the pair apart
// by a / (a + 2 f + 2 w) of their own 1 m, the node edges by their shares).
double Separation(const Eigen::Matrix3d& front_end, const GraphSlamOptions& options) {
  PoseGraph graph;
  graph.AddVertex(Pose2());                // S
  graph.AddVertex(Pose2(0.02, 0.0, 0.0));  // A
  graph.AddVertex(Pose2(0.97, 0.0, 0.0));  // B
  graph.AddEdge(Edge(0, 1, Pose2(0.0, 0.0, 0.0), front_end));
  graph.AddEdge(Edge(0, 2, Pose2(1.0, 0.0, 0.0), front_end));
  graph.AddEdge(Edge(1, 2, Pose2(1.0, 0.0, 0.0), front_end));
  const Pose2 odometry(1.1, 0.0, 0.0);
  graph.AddEdge({1, 2, odometry, OdometryInformation(odometry, options), options.odometry_huber_delta});
  graph.Optimize({});
  return graph.pose(2).x() - graph.pose(1).x();
}

double ExpectedSeparation(double a, double f, double w) { return (a + 2 * f + 2.2 * w) / (a + 2 * f + 2 * w); }

TEST(GraphSlamEdges, OdometryInformationFollowsTheDocumentedNoiseModel) {
  const GraphSlamOptions o;
  const Pose2 z(0.3, 0.4, -0.2);  // d = 0.5 m
  const Eigen::Matrix3d info = OdometryInformation(z, o);
  const double sx = o.odometry_min_translation_sigma + o.odometry_translation_noise * 0.5;
  const double sy = o.odometry_min_translation_sigma + o.odometry_lateral_noise * 0.5;
  const double st = o.odometry_min_rotation_sigma + o.odometry_rotation_noise * 0.2 + o.odometry_rotation_per_m * 0.5;
  EXPECT_NEAR(info(0, 0), 1.0 / (sx * sx), 1e-9);
  EXPECT_NEAR(info(1, 1), 1.0 / (sy * sy), 1e-9);
  EXPECT_NEAR(info(2, 2), 1.0 / (st * st), 1e-9);
  EXPECT_EQ(info(0, 1), 0.0);
}

TEST(GraphSlamEdges, OdometryEdgeBlendsWithFixedFrontEndEdgesByTheirInformation) {
  const GraphSlamOptions o;  // fixed isotropic front-end edges (intra_information_from_scan off)
  const Eigen::Matrix3d fixed =
      Eigen::Vector3d(o.intra_translation_weight, o.intra_translation_weight, o.intra_rotation_weight).asDiagonal();
  const double w = OdometryInformation(Pose2(1.1, 0.0, 0.0), o)(0, 0);
  const double s = Separation(fixed, o);
  EXPECT_NEAR(s, ExpectedSeparation(fixed(0, 0), fixed(0, 0), w), 1e-6);
  EXPECT_LT(s, 1.01);  // 1 cm front-end edges outweigh 6 cm odometry
}

TEST(GraphSlamEdges, InACorridorShapedFrontEndEdgesLeaveTheMotionAlongItToTheOdometry) {
  const LikelihoodField field = CorridorField();
  const ScanMatchResult match = RefineScanMatch(field, CorridorPoints(), Pose2(), std::nullopt, RefineOptions{});
  EXPECT_LT(match.pose.translation().norm(), 1e-6);
  // The scan's own information: next to nothing along the corridor, plenty across it.
  ASSERT_GT(match.scan_information(1, 1), 0.0);
  EXPECT_LT(match.scan_information(0, 0), 1e-6 * match.scan_information(1, 1));
  const GraphSlamOptions o;
  const Eigen::Matrix3d shaped =
      NormalisedInformation(match.scan_information, o.intra_translation_weight, o.intra_rotation_weight);
  // Across the corridor the best constrained direction gets the full weight; along it only the 1 % floor.
  EXPECT_NEAR(shaped(1, 1), 1.01 * o.intra_translation_weight, 1e-6 * o.intra_translation_weight);
  EXPECT_NEAR(shaped(0, 0), 0.01 * o.intra_translation_weight, 1e-6 * o.intra_translation_weight);
  const double w = OdometryInformation(Pose2(1.1, 0.0, 0.0), o)(0, 0);
  const double s = Separation(shaped, o);
  EXPECT_NEAR(s, ExpectedSeparation(shaped(0, 0), shaped(0, 0), w), 1e-4);
  EXPECT_GT(s, 1.05);  // nearer the odometry's 1.1 m than the front end's 1.0 m
}

TEST(GraphSlamEdges, LoopWindowPathLengthsTakeClosuresAsShortcuts) {
  // A ring 0-1-2-3-4-5-0 of 1 m steps and a closure 0-3 of cost 0: 3 is as near as 0, 4 is 1 m away.
  PathLinks links(6);
  const auto link = [&links](int a, int b, double cost) {
    links[static_cast<std::size_t>(a)].emplace_back(b, cost);
    links[static_cast<std::size_t>(b)].emplace_back(a, cost);
  };
  for (int i = 0; i < 6; ++i) link(i, (i + 1) % 6, 1.0);
  EXPECT_DOUBLE_EQ(ShortestPathLengths(links, 0, 10.0)[3], 3.0);
  link(0, 3, 0.0);
  const std::vector<double> d = ShortestPathLengths(links, 0, 10.0);
  EXPECT_DOUBLE_EQ(d[3], 0.0);
  EXPECT_DOUBLE_EQ(d[4], 1.0);
  EXPECT_DOUBLE_EQ(d[2], 1.0);
  EXPECT_DOUBLE_EQ(d[1], 1.0);
  // Beyond max_distance: unreached.
  EXPECT_EQ(ShortestPathLengths(links, 1, 1.5)[4], std::numeric_limits<double>::infinity());
  EXPECT_DOUBLE_EQ(ShortestPathLengths(links, 1, 1.5)[3], 1.0);
}

}  // namespace
}  // namespace semnav::slam
