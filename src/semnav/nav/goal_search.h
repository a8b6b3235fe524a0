#pragma once

// A reachable navigation goal next to an object (seed 001 §D, "navigation goal calculation").
// The object's centre usually lies on occupied cells, so the goal is moved: step from the centre
// along the four directions of the object's axes (+e_x, -e_x, +e_y, -e_y, rotated by its yaw) and
// take, on each, the first known-free cell at least psi (the safety distance, half the robot's
// diameter) from every occupied cell; of those candidates the one nearest the object,
// arg min |d_i|, is the goal, facing the object.
// Additions to the paper's rule: a ray may start inside occupied/unknown cells (the object itself and
// what it stands on) but stops when it meets an obstacle again after free space (a wall between the
// object and the next room), and candidates can be filtered (e.g. reachable from the robot). When
// all four axes are blocked, a ring search takes the nearest acceptable cell within max_ring_radius
// that sees the object: walking from the cell towards the object's centre, the first obstacle met is
// the object itself (within object_radius + 1.5 cells of its centre), not a wall in between. When
// nothing is found the result is a kGoalUnreachable error saying so.

#include <Eigen/Core>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "semnav/core/error.h"
#include "semnav/core/pose2.h"
#include "semnav/nav/costmap.h"

namespace semnav::nav {

struct GoalSearchOptions {
  // psi of seed 001 §D: minimum distance (m) from the goal cell centre to any occupied cell.
  double safety_distance = 0.2;
  // Step along the axes (m); 0 = the costmap's resolution.
  double step = 0.0;
  // How far (m) from the object's centre the axis search goes.
  double max_axis_distance = 2.5;
  // Radius (m) of the fallback ring search.
  double max_ring_radius = 3.0;

  Status Validate() const;
};

struct GoalCandidate {
  Pose2 pose;                 // the goal cell's centre, facing the object
  CellIndex cell;
  double distance_to_object = 0.0;  // |d_i|, m
  std::string method;         // "axis +e_x" ... or "ring"
};

// Candidates sorted nearest-first (one per unblocked axis, or the ring cells when every axis is
// blocked). `accept` (optional) filters cells beyond the safety rule, e.g. reachability.
// `object_radius`: half the diagonal of the object's footprint (m).
Result<std::vector<GoalCandidate>> FindGoalCandidates(const Costmap& costmap, const Eigen::Vector2d& object_center,
                                                      double object_yaw, const GoalSearchOptions& options,
                                                      const std::function<bool(const CellIndex&)>& accept = {},
                                                      double object_radius = 0.0);

// The nearest candidate (seed 001's arg min |d_i|).
Result<GoalCandidate> FindGoal(const Costmap& costmap, const Eigen::Vector2d& object_center, double object_yaw,
                               const GoalSearchOptions& options,
                               const std::function<bool(const CellIndex&)>& accept = {}, double object_radius = 0.0);

}  // namespace semnav::nav
