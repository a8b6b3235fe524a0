#include "semnav/objects/assignment.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

namespace semnav::objects {
namespace {

// Brute force over all injective maps rows -> cols (rows <= cols), for checking the solver.
double BruteForceBest(const Eigen::MatrixXd& cost) {
  std::vector<int> cols(cost.cols());
  std::iota(cols.begin(), cols.end(), 0);
  double best = std::numeric_limits<double>::infinity();
  do {
    double total = 0.0;
    for (int i = 0; i < cost.rows(); ++i) total += cost(i, cols[i]);
    best = std::min(best, total);
  } while (std::next_permutation(cols.begin(), cols.end()));
  return best;
}

TEST(Assignment, MatchesBruteForceOnRandomMatrices) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> value(0.0, 10.0);
  for (int trial = 0; trial < 50; ++trial) {
    const int rows = 1 + trial % 5;
    const int cols = rows + trial % 3;
    Eigen::MatrixXd cost(rows, cols);
    for (int i = 0; i < rows; ++i) {
      for (int j = 0; j < cols; ++j) cost(i, j) = value(rng);
    }
    const std::vector<int> a = SolveAssignment(cost);
    double total = 0.0;
    std::vector<int> seen;
    for (int i = 0; i < rows; ++i) {
      ASSERT_GE(a[i], 0);
      total += cost(i, a[i]);
      seen.push_back(a[i]);
    }
    std::sort(seen.begin(), seen.end());
    EXPECT_EQ(std::adjacent_find(seen.begin(), seen.end()), seen.end());
    EXPECT_NEAR(total, BruteForceBest(cost), 1e-9);
    // The transposed (tall) problem has the same optimum.
    const std::vector<int> t = SolveAssignment(cost.transpose());
    double total_t = 0.0;
    for (int j = 0; j < cols; ++j) {
      if (t[j] >= 0) total_t += cost(t[j], j);
    }
    EXPECT_NEAR(total_t, total, 1e-9);
  }
}

TEST(Assignment, GreedyWouldBeWrongHere) {
  // Greedy takes (0,0) = 1 and is left with (1,1) = 10; the optimum is 2 + 2.
  Eigen::MatrixXd cost(2, 2);
  cost << 1, 2, 2, 10;
  EXPECT_EQ(SolveAssignment(cost), (std::vector<int>{1, 0}));
}

TEST(Assignment, GateLeavesFarRowsUnassigned) {
  Eigen::MatrixXd cost(3, 2);
  cost << 0.5, 50, 40, 1.0, 30, 20;
  EXPECT_EQ(SolveGatedAssignment(cost, 9.21), (std::vector<int>{0, 1, -1}));
  EXPECT_EQ(SolveGatedAssignment(Eigen::MatrixXd(0, 3), 9.21).size(), 0u);
  EXPECT_EQ(SolveGatedAssignment(Eigen::MatrixXd(2, 0), 9.21), (std::vector<int>{-1, -1}));
}

}  // namespace
}  // namespace semnav::objects
