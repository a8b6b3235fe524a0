#include "semnav/core/grid_index.h"

#include <gtest/gtest.h>

namespace semnav {
namespace {

TEST(GridIndex, FloorNotTruncationForNegativeCoordinates) {
  const Eigen::Vector2d origin(0.0, 0.0);
  // Seed 000 eq. 10 with int() would put -0.03 into cell 0; the cell containing it is -1.
  EXPECT_EQ(CellIndexFromWorld({-0.03, 0.03}, origin, 0.05), (CellIndex{-1, 0}));
  EXPECT_EQ(CellIndexFromWorld({0.0, -0.0001}, origin, 0.05), (CellIndex{0, -1}));
  EXPECT_EQ(CellIndexFromWorld({0.124, 0.126}, origin, 0.05), (CellIndex{2, 2}));
}

TEST(GridIndex, OriginOffsetAndCellCentreRoundTrip) {
  const Eigen::Vector2d origin(-10.0, -5.0);
  for (int x = -20; x <= 20; ++x) {
    for (int y = -20; y <= 20; ++y) {
      const CellIndex cell{x, y};
      EXPECT_EQ(CellIndexFromWorld(CellCenterToWorld(cell, origin, 0.1), origin, 0.1), cell);
    }
  }
  EXPECT_EQ(CellIndexFromWorld({-10.0, -5.0}, origin, 0.1), (CellIndex{0, 0}));
}

}  // namespace
}  // namespace semnav
