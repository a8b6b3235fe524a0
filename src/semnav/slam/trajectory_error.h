#pragma once

// Absolute trajectory error of a SLAM trajectory against a ground-truth trajectory (TUM files, e.g.
// the simulator's ground_truth/trajectory.txt): each estimated pose is paired with the ground-truth
// pose nearest in time (within a tolerance) and scored raw (both in the same map frame, as the
// simulator's SLAM runs start at the true pose) and after the best rigid SE(2) fit of the estimated
// positions onto the true ones (Umeyama 1991, without scale; Sturm et al. 2012's ATE, in 2D), which
// removes a global offset / rotation and leaves the shape error.

#include <vector>

#include "semnav/core/error.h"
#include "semnav/core/pose2.h"
#include "semnav/slam/relations_metric.h"

namespace semnav::slam {

struct TrajectoryErrorOptions {
  // An estimated pose is matched to the ground-truth pose nearest in time if within this (s).
  double max_time_difference = 1e-3;

  Status Validate() const;
};

struct TrajectoryErrorReport {
  int matched = 0;      // estimated poses paired with a ground-truth pose
  int unmatched = 0;    // estimated poses without one
  MeanStd translation;  // m, |p_est - p_true|
  double translation_rmse = 0.0;
  MeanStd rotation;             // deg, |wrap(theta_est - theta_true)|
  MeanStd aligned_translation;  // after the rigid fit
  double aligned_translation_rmse = 0.0;
  MeanStd aligned_rotation;
  Pose2 T_truth_estimate;  // the rigid fit: maps estimated positions onto the true ones
};

// Fails (kInvalidArgument) with fewer than 2 matched poses.
Result<TrajectoryErrorReport> EvaluateTrajectory(const std::vector<TimedPose>& estimate,
                                                 const std::vector<TimedPose>& truth,
                                                 const TrajectoryErrorOptions& options = {});

}  // namespace semnav::slam
