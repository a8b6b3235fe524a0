#include "semnav/objects/assignment.h"

#include <algorithm>
#include <limits>

namespace semnav::objects {
namespace {

// rows <= cols required. Potentials u (rows) and v (cols), 1-based with column 0 as the virtual start
// (the classic e-maxx formulation): each row is inserted by a Dijkstra-like search for the cheapest
// augmenting path in reduced costs, O(rows^2 cols) overall.
std::vector<int> SolveWide(const Eigen::MatrixXd& a) {
  const int n = static_cast<int>(a.rows());
  const int m = static_cast<int>(a.cols());
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> u(n + 1, 0.0), v(m + 1, 0.0);
  std::vector<int> p(m + 1, 0), way(m + 1, 0);  // p[j]: row matched to column j (1-based), 0 = none
  for (int i = 1; i <= n; ++i) {
    p[0] = i;
    int j0 = 0;
    std::vector<double> minv(m + 1, inf);
    std::vector<char> used(m + 1, 0);
    do {
      used[j0] = 1;
      const int i0 = p[j0];
      double delta = inf;
      int j1 = 0;
      for (int j = 1; j <= m; ++j) {
        if (used[j]) continue;
        const double cur = a(i0 - 1, j - 1) - u[i0] - v[j];
        if (cur < minv[j]) {
          minv[j] = cur;
          way[j] = j0;
        }
        if (minv[j] < delta) {
          delta = minv[j];
          j1 = j;
        }
      }
      for (int j = 0; j <= m; ++j) {
        if (used[j]) {
          u[p[j]] += delta;
          v[j] -= delta;
        } else {
          minv[j] -= delta;
        }
      }
      j0 = j1;
    } while (p[j0] != 0);
    do {
      const int j1 = way[j0];
      p[j0] = p[j1];
      j0 = j1;
    } while (j0 != 0);
  }
  std::vector<int> row_to_col(n, -1);
  for (int j = 1; j <= m; ++j) {
    if (p[j] != 0) row_to_col[p[j] - 1] = j - 1;
  }
  return row_to_col;
}

}  // namespace

std::vector<int> SolveAssignment(const Eigen::MatrixXd& cost) {
  if (cost.rows() == 0 || cost.cols() == 0) return std::vector<int>(cost.rows(), -1);
  // Forbidden entries are clamped so the potentials stay finite.
  const Eigen::MatrixXd clamped = cost.cwiseMin(kForbiddenCost);
  std::vector<int> result;
  if (cost.rows() <= cost.cols()) {
    result = SolveWide(clamped);
  } else {
    const std::vector<int> col_to_row = SolveWide(clamped.transpose());
    result.assign(cost.rows(), -1);
    for (int j = 0; j < static_cast<int>(col_to_row.size()); ++j) {
      if (col_to_row[j] >= 0) result[col_to_row[j]] = j;
    }
  }
  for (int i = 0; i < static_cast<int>(result.size()); ++i) {
    if (result[i] >= 0 && cost(i, result[i]) >= kForbiddenCost) result[i] = -1;
  }
  return result;
}

std::vector<int> SolveGatedAssignment(const Eigen::MatrixXd& cost, double unassigned_cost) {
  const int n = static_cast<int>(cost.rows());
  const int m = static_cast<int>(cost.cols());
  // [cost | dummy]: row i's own dummy column costs `unassigned_cost`, the other dummies are forbidden.
  Eigen::MatrixXd augmented = Eigen::MatrixXd::Constant(n, m + n, kForbiddenCost);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < m; ++j) {
      if (cost(i, j) <= unassigned_cost) augmented(i, j) = cost(i, j);
    }
    augmented(i, m + i) = unassigned_cost;
  }
  std::vector<int> result = SolveAssignment(augmented);
  for (int& j : result) {
    if (j >= m) j = -1;
  }
  return result;
}

}  // namespace semnav::objects
