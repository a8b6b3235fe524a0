#include "semnav/slam/scan_matcher.h"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>

namespace semnav::slam {
namespace {

struct WallSegment {
  Eigen::Vector2d a, b;
};

// A 8 x 6 m room with a box and a pillar; walls lie on cell centres of the 5 cm grid.
std::vector<WallSegment> Room() {
  const auto seg = [](double ax, double ay, double bx, double by) { return WallSegment{{ax, ay}, {bx, by}}; };
  return {seg(-3.975, -2.975, 4.025, -2.975), seg(4.025, -2.975, 4.025, 3.025), seg(4.025, 3.025, -3.975, 3.025),
          seg(-3.975, 3.025, -3.975, -2.975), seg(1.025, 0.525, 2.025, 0.525),  seg(2.025, 0.525, 2.025, 1.525),
          seg(2.025, 1.525, 1.025, 1.525),    seg(1.025, 1.525, 1.025, 0.525),  seg(-2.025, -1.025, -1.525, -1.025),
          seg(-1.525, -1.025, -1.525, -1.525)};
}

grid::OccupancyGrid RasterizedRoom() {
  grid::OccupancyGridOptions options;
  grid::OccupancyGrid grid(options, Eigen::Vector2d(-5.0, -4.0), 200, 160);
  for (const WallSegment& s : Room()) {
    const int n = static_cast<int>((s.b - s.a).norm() / 0.005) + 1;
    for (int i = 0; i <= n; ++i) grid.SetLogOdds(grid.WorldToCell(s.a + (s.b - s.a) * (double(i) / n)), 3.0f);
  }
  return grid;
}

// Exact ray casting against the segments: beam endpoints in the laser frame.
std::vector<Eigen::Vector2d> SimulateScan(const Pose2& T_map_laser, int beams) {
  std::vector<Eigen::Vector2d> points;
  for (int i = 0; i < beams; ++i) {
    const double angle = -kPi / 2 + kPi * i / (beams - 1);
    const Eigen::Vector2d o = T_map_laser.translation();
    const Eigen::Vector2d d(std::cos(T_map_laser.theta() + angle), std::sin(T_map_laser.theta() + angle));
    double best = 1e9;
    for (const WallSegment& s : Room()) {
      const Eigen::Vector2d e = s.b - s.a;
      const double den = d.x() * e.y() - d.y() * e.x();
      if (std::abs(den) < 1e-12) continue;
      const Eigen::Vector2d w = s.a - o;
      const double t = (w.x() * e.y() - w.y() * e.x()) / den;
      const double u = (w.x() * d.y() - w.y() * d.x()) / den;
      if (t > 0 && u >= 0 && u <= 1) best = std::min(best, t);
    }
    if (best < 1e8) points.push_back(Eigen::Vector2d(std::cos(angle), std::sin(angle)) * best);
  }
  return points;
}

TEST(ScanMatcher, RefinementRecoversAKnownOffset) {
  const grid::OccupancyGrid grid = RasterizedRoom();
  const LikelihoodField field = LikelihoodField::FromOccupancyGrid(grid, {});
  const Pose2 truth(0.3, -0.4, 0.5);
  const auto points = SimulateScan(truth, 361);
  const Pose2 start = truth * Pose2(0.04, -0.03, DegToRad(2.0));
  const ScanMatchResult r = RefineScanMatch(field, points, start, std::nullopt, RefineOptions{});
  EXPECT_LT((r.pose.translation() - truth.translation()).norm(), 0.01) << r.pose;
  EXPECT_LT(std::abs(RadToDeg(WrapAngle(r.pose.theta() - truth.theta()))), 0.2) << r.pose;
  EXPECT_GT(r.score, 0.8);
  EXPECT_GT(r.covariance(0, 0), 0.0);
  EXPECT_LT(r.covariance(0, 0), 1e-3);
}

TEST(ScanMatcher, BranchAndBoundThenRefinementRecoversALargeOffset) {
  const grid::OccupancyGrid grid = RasterizedRoom();
  const LikelihoodField field = LikelihoodField::FromOccupancyGrid(grid, {});
  const FieldPyramid pyramid(field, 6);
  const Pose2 truth(-0.5, 0.8, -2.0);
  const auto points = SimulateScan(truth, 180);
  const Pose2 start = truth * Pose2(0.45, 0.3, DegToRad(10.0));
  CorrelativeSearchOptions options;
  options.linear_window = 0.8;
  options.angular_window = DegToRad(15.0);
  const auto coarse = CorrelativeScanMatch(pyramid, points, start, options);
  ASSERT_TRUE(coarse.has_value());
  EXPECT_LT((coarse->pose.translation() - truth.translation()).norm(), 0.08) << coarse->pose;
  const ScanMatchResult r = RefineScanMatch(field, points, coarse->pose, std::nullopt, RefineOptions{});
  EXPECT_LT((r.pose.translation() - truth.translation()).norm(), 0.01) << r.pose;
  EXPECT_LT(std::abs(RadToDeg(WrapAngle(r.pose.theta() - truth.theta()))), 0.2) << r.pose;
}

TEST(ScanMatcher, BranchAndBoundFindsTheSameBestAsExhaustiveSearch) {
  const grid::OccupancyGrid grid = RasterizedRoom();
  const LikelihoodField field = LikelihoodField::FromOccupancyGrid(grid, {});
  const FieldPyramid pyramid(field, 5);
  const FieldPyramid flat(field, 1);  // one level: branch and bound degenerates to exhaustive search
  const auto points = SimulateScan(Pose2(1.0, -1.0, 2.5), 90);
  CorrelativeSearchOptions options;
  options.linear_window = 0.3;
  options.angular_window = 0.1;
  options.min_score = 0.1;
  const auto a = CorrelativeScanMatch(pyramid, points, Pose2(1.1, -0.95, 2.45), options);
  const auto b = CorrelativeScanMatch(flat, points, Pose2(1.1, -0.95, 2.45), options);
  ASSERT_TRUE(a && b);
  EXPECT_DOUBLE_EQ(a->score, b->score);
  EXPECT_TRUE(a->pose.isApprox(b->pose, 1e-9));
}

TEST(ScanMatcher, NoMatchBelowTheMinimumScore) {
  const grid::OccupancyGrid grid = RasterizedRoom();
  const LikelihoodField field = LikelihoodField::FromOccupancyGrid(grid, {});
  const FieldPyramid pyramid(field, 4);
  const std::vector<Eigen::Vector2d> far_points = {{50.0, 0.0}, {0.0, 60.0}};
  EXPECT_FALSE(CorrelativeScanMatch(pyramid, far_points, Pose2(), CorrelativeSearchOptions{}).has_value());
}

// With no scan points the covariance is that of the prior alone, sigma_r^2 (J^T J)^-1 with the
// residual floor sigma_r^2 = 1e-6: J^T J = R diag(w_along^2, w_lateral^2) R^T in the translation block,
// R the predicted heading. Heading +90 deg: across the heading is world x.
TEST(ScanMatcher, LateralPriorWeightActsAcrossThePredictedHeading) {
  const LikelihoodField field(Eigen::Vector2d::Zero(), 0.05, 10, 10);
  RefineOptions options;
  options.translation_weight = 10.0;
  options.lateral_weight = 40.0;
  options.rotation_weight = 5.0;
  const Pose2 prior(1.0, 2.0, kPi / 2);
  const ScanMatchResult r = RefineScanMatch(field, {}, prior, prior, options);
  EXPECT_TRUE(r.pose.isApprox(prior, 1e-12)) << r.pose;
  EXPECT_NEAR(r.covariance(0, 0), 1e-6 / (40.0 * 40.0), 1e-12);
  EXPECT_NEAR(r.covariance(1, 1), 1e-6 / (10.0 * 10.0), 1e-12);
  EXPECT_NEAR(r.covariance(2, 2), 1e-6 / (5.0 * 5.0), 1e-12);
  EXPECT_NEAR(r.covariance(0, 1), 0.0, 1e-15);
  EXPECT_TRUE(r.scan_information.isZero());  // no points, no information from the scan
}

TEST(FieldPyramid, EachLevelIsTheMaximumOverItsBlock) {
  // Odd sizes, and widths below 2^h for the top levels: every border strip of the separable passes.
  for (const auto& [w, h] : {std::pair{37, 23}, std::pair{3, 5}, std::pair{1, 1}}) {
    LikelihoodField field(Eigen::Vector2d(-1.0, 2.0), 0.05, w, h);
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        field.MutableCell(x, y) = static_cast<std::uint8_t>((x * 73 + y * 151 + x * y * 7) % 256);
      }
    }
    const FieldPyramid pyramid(field, 5);
    for (int level = 0; level < 5; ++level) {
      const int size = 1 << level;
      for (int y = -size - 1; y <= h + 1; ++y) {
        for (int x = -size - 1; x <= w + 1; ++x) {
          int expected = 0;
          for (int v = y; v < y + size; ++v) {
            for (int u = x; u < x + size; ++u) expected = std::max(expected, static_cast<int>(field.Cell(u, v)));
          }
          ASSERT_EQ(pyramid.At(level, x, y), expected)
              << w << "x" << h << " level " << level << " at " << x << "," << y;
        }
      }
    }
  }
}

}  // namespace
}  // namespace semnav::slam
