#include "semnav/core/polygon.h"

#include <gtest/gtest.h>

#include <cmath>

namespace semnav {
namespace {

// An L-shaped (concave) room: the 2 x 2 square minus its top-right 1 x 1 quarter.
const std::vector<Eigen::Vector2d> kLShape = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};

TEST(PolygonContains, ConcaveOutline) {
  EXPECT_TRUE(PolygonContains(kLShape, {0.5, 0.5}));
  EXPECT_TRUE(PolygonContains(kLShape, {1.5, 0.5}));
  EXPECT_TRUE(PolygonContains(kLShape, {0.5, 1.5}));
  EXPECT_FALSE(PolygonContains(kLShape, {1.5, 1.5}));  // the missing quarter
  EXPECT_FALSE(PolygonContains(kLShape, {-0.1, 0.5}));
  EXPECT_FALSE(PolygonContains(kLShape, {0.5, 2.1}));
}

TEST(PolygonContains, VertexOrderDoesNotMatter) {
  const std::vector<Eigen::Vector2d> clockwise(kLShape.rbegin(), kLShape.rend());
  EXPECT_TRUE(PolygonContains(clockwise, {0.5, 1.5}));
  EXPECT_FALSE(PolygonContains(clockwise, {1.5, 1.5}));
}

TEST(PolygonContains, DegeneratePolygonsContainNothing) {
  EXPECT_FALSE(PolygonContains({}, {0, 0}));
  EXPECT_FALSE(PolygonContains({{0, 0}, {1, 1}}, {0.5, 0.5}));
}

TEST(DistanceToPolygon, ZeroInsideAndEuclideanOutside) {
  EXPECT_DOUBLE_EQ(DistanceToPolygon(kLShape, {0.5, 0.5}), 0.0);
  EXPECT_NEAR(DistanceToPolygon(kLShape, {1.5, 1.5}), 0.5, 1e-12);      // to the inner corner's edges
  EXPECT_NEAR(DistanceToPolygon(kLShape, {3, 0.5}), 1.0, 1e-12);        // to the edge x = 2
  EXPECT_NEAR(DistanceToPolygon(kLShape, {3, 3}), std::sqrt(5.0), 1e-12);  // vertices (2, 1) and (1, 2) tie
  EXPECT_TRUE(std::isinf(DistanceToPolygon({}, {0, 0})));
}

}  // namespace
}  // namespace semnav
