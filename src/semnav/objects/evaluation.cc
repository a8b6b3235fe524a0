#include "semnav/objects/evaluation.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "semnav/objects/assignment.h"

namespace semnav::objects {
namespace {

double Distance(const MappedObject& a, const MappedObject& b, bool planar) {
  return planar ? (a.position - b.position).head<2>().norm() : (a.position - b.position).norm();
}

// Matches mapped[rows] to truth[cols] of one class; returns pairs (row, col) by index into the lists.
std::vector<std::pair<int, int>> MatchClass(const std::vector<int>& rows, const std::vector<int>& cols,
                                            const std::vector<MappedObject>& mapped,
                                            const std::vector<MappedObject>& truth, const EvaluationOptions& options) {
  Eigen::MatrixXd cost = Eigen::MatrixXd::Constant(static_cast<int>(rows.size()), static_cast<int>(cols.size()),
                                                   kForbiddenCost);
  for (int i = 0; i < cost.rows(); ++i) {
    for (int j = 0; j < cost.cols(); ++j) {
      const double d = Distance(mapped[rows[i]], truth[cols[j]], options.planar);
      if (d <= options.match_distance) cost(i, j) = d;
    }
  }
  std::vector<std::pair<int, int>> pairs;
  if (options.optimal) {
    // SolveAssignment makes min(rows, cols) pairs; forbidden pairs cost kForbiddenCost each, far more
    // than any sum of allowed distances, so the optimum first maximises the number of allowed matches,
    // then minimises their summed distance. Forbidden pairs are dropped from its result.
    const std::vector<int> assignment = SolveAssignment(cost);
    for (int i = 0; i < cost.rows(); ++i) {
      if (assignment[i] >= 0) pairs.emplace_back(rows[i], cols[assignment[i]]);
    }
    return pairs;
  }
  std::vector<std::tuple<double, int, int>> candidates;
  for (int i = 0; i < cost.rows(); ++i) {
    for (int j = 0; j < cost.cols(); ++j) {
      if (cost(i, j) < kForbiddenCost) candidates.emplace_back(cost(i, j), i, j);
    }
  }
  std::sort(candidates.begin(), candidates.end());
  std::set<int> used_rows, used_cols;
  for (const auto& [d, i, j] : candidates) {
    if (used_rows.contains(i) || used_cols.contains(j)) continue;
    used_rows.insert(i);
    used_cols.insert(j);
    pairs.emplace_back(rows[i], cols[j]);
  }
  return pairs;
}

}  // namespace

std::string EvaluationOptions::Validate() const {
  if (!(match_distance > 0.0)) return "match_distance: must be > 0";
  return {};
}

double ClassScores::precision() const {
  const int claimed = true_positives + false_positives;
  return claimed == 0 ? 1.0 : static_cast<double>(true_positives) / claimed;
}

double ClassScores::recall() const {
  const int present = true_positives + false_negatives;
  return present == 0 ? 1.0 : static_cast<double>(true_positives) / present;
}

double Percentile(std::vector<double> values, double percent) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const double rank = std::clamp(percent, 0.0, 100.0) / 100.0 * static_cast<double>(values.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(rank));
  const std::size_t hi = std::min(lo + 1, values.size() - 1);
  return values[lo] + (rank - static_cast<double>(lo)) * (values[hi] - values[lo]);
}

Evaluation EvaluateObjectMap(const std::vector<MappedObject>& mapped, const std::vector<MappedObject>& ground_truth,
                             const EvaluationOptions& options) {
  Evaluation evaluation;
  evaluation.match_of_mapped.assign(mapped.size(), -1);
  std::map<std::string, std::pair<std::vector<int>, std::vector<int>>> by_class;
  for (int i = 0; i < static_cast<int>(mapped.size()); ++i) by_class[mapped[i].class_name].first.push_back(i);
  for (int j = 0; j < static_cast<int>(ground_truth.size()); ++j) by_class[ground_truth[j].class_name].second.push_back(j);
  for (const auto& [class_name, lists] : by_class) {
    const auto pairs = MatchClass(lists.first, lists.second, mapped, ground_truth, options);
    ClassScores& scores = evaluation.per_class[class_name];
    scores.true_positives = static_cast<int>(pairs.size());
    scores.false_positives = static_cast<int>(lists.first.size() - pairs.size());
    scores.false_negatives = static_cast<int>(lists.second.size() - pairs.size());
    for (const auto& [i, j] : pairs) {
      evaluation.match_of_mapped[i] = j;
      evaluation.errors.push_back(Distance(mapped[i], ground_truth[j], options.planar));
    }
    evaluation.overall.true_positives += scores.true_positives;
    evaluation.overall.false_positives += scores.false_positives;
    evaluation.overall.false_negatives += scores.false_negatives;
  }
  evaluation.median_error = Percentile(evaluation.errors, 50.0);
  evaluation.p95_error = Percentile(evaluation.errors, 95.0);
  return evaluation;
}

std::string FormatEvaluationTable(const Evaluation& e) {
  std::vector<std::pair<std::string, ClassScores>> columns(e.per_class.begin(), e.per_class.end());
  columns.emplace_back("All", e.overall);
  std::string out = fmt::format("{:<10}", "Metric");
  for (const auto& [name, scores] : columns) out += fmt::format(" {:>14}", name);
  out += "\n";
  auto row = [&](const char* label, auto value) {
    out += fmt::format("{:<10}", label);
    for (const auto& [name, scores] : columns) out += fmt::format(" {:>14}", value(scores));
    out += "\n";
  };
  row("TP", [](const ClassScores& s) { return std::to_string(s.true_positives); });
  row("FP", [](const ClassScores& s) { return std::to_string(s.false_positives); });
  row("FN", [](const ClassScores& s) { return std::to_string(s.false_negatives); });
  row("Precision", [](const ClassScores& s) { return fmt::format("{:.1f}%", 100.0 * s.precision()); });
  row("Recall", [](const ClassScores& s) { return fmt::format("{:.1f}%", 100.0 * s.recall()); });
  out += fmt::format("position error (m): median {:.3f}, p95 {:.3f} over {} matches\n", e.median_error, e.p95_error,
                     e.errors.size());
  return out;
}

}  // namespace semnav::objects
