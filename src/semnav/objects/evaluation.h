#pragma once

// Map evaluation as in seed 002 table 4: a mapped object is a true positive when it is matched to a
// ground-truth object of the same class within `match_distance` (planar, metres); unmatched mapped
// objects are false positives, unmatched ground-truth objects false negatives. Precision = TP / (TP +
// FP), recall = TP / (TP + FN), per class and overall, plus the median and 95th percentile of the
// matched position errors. Each ground-truth object matches at most one mapped object (so a cluster
// of plots around one object counts one TP and the rest FP, as the paper counts them).

#include <map>
#include <string>
#include <vector>

#include "semnav/objects/mapped_object.h"

namespace semnav::objects {

struct EvaluationOptions {
  double match_distance = 0.5;  // m
  // Optimal: one Hungarian assignment per class minimising the summed distance; greedy: nearest pairs
  // first. Optimal never has fewer TPs than greedy.
  bool optimal = true;
  bool planar = true;  // xy distance (2D maps); false: xyz
  std::string Validate() const;
};

struct ClassScores {
  int true_positives = 0;
  int false_positives = 0;
  int false_negatives = 0;
  double precision() const;  // 1 when nothing was mapped (no false claims)
  double recall() const;     // 1 when there was nothing to find
};

struct Evaluation {
  std::map<std::string, ClassScores> per_class;  // every class of either list
  ClassScores overall;
  std::vector<double> errors;  // matched position errors, m
  double median_error = 0.0;
  double p95_error = 0.0;
  // For each mapped object: the index of its ground-truth match, or -1.
  std::vector<int> match_of_mapped;
};

Evaluation EvaluateObjectMap(const std::vector<MappedObject>& mapped, const std::vector<MappedObject>& ground_truth,
                             const EvaluationOptions& options);

// Seed 002 table 4 layout (rows TP, FP, FN, Precision, Recall; a column per class and "All"), then the
// position errors.
std::string FormatEvaluationTable(const Evaluation& evaluation);

// Percentile (0..100) by linear interpolation of the sorted values; 0 for an empty list.
double Percentile(std::vector<double> values, double percent);

}  // namespace semnav::objects
