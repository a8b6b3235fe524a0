#pragma once

// Optimal one-to-one assignment (the Hungarian method, Kuhn-Munkres, in the O(n^2 m) shortest
// augmenting path form with row/column potentials of Jonker & Volgenant). Hand-rolled because Debian 12
// packages no small C++ assignment solver (dlib and OR-tools are far too heavy for one function; OpenCV
// has none public), and the matrices here are tiny (detections x hypotheses of one class per frame).

#include <Eigen/Core>
#include <vector>

namespace semnav::objects {

// Costs at or above this are "not allowed": such pairs are never returned.
inline constexpr double kForbiddenCost = 1e12;

// Minimum-total-cost assignment of rows to columns of `cost` (any shape; each row gets at most one
// column and vice versa, min(rows, cols) pairs are made when possible). Returns, for each row, its
// column or -1. Pairs whose cost is >= kForbiddenCost are dropped from the result.
std::vector<int> SolveAssignment(const Eigen::MatrixXd& cost);

// Gated assignment: a row may also stay unassigned at cost `unassigned_cost` (a pair costing more is
// never chosen over leaving both unassigned), and pairs costing more than it are forbidden. Used for
// track-to-detection association with a chi-square gate.
std::vector<int> SolveGatedAssignment(const Eigen::MatrixXd& cost, double unassigned_cost);

}  // namespace semnav::objects
