#pragma once

// The relations metric of Kümmerle et al., "On measuring the accuracy of SLAM algorithms" (Autonomous
// Robots 27(4), 2009), as their metricEvaluator computes it: for each ground-truth relation
// (t1, t2, d*) the estimated relation is d = P(t1)^-1 P(t2), e_t = ||d.xy - d*.xy||, e_r = |wrap(d.yaw -
// d*.yaw)| (degrees); mean and standard deviation of e_t, e_t^2, e_r and e_r^2 over all relations.

#include <cmath>
#include <filesystem>
#include <vector>

#include "semnav/core/error.h"
#include "semnav/core/pose2.h"

namespace semnav::slam {

struct Relation {
  double t1 = 0.0;  // FLASER ipc_timestamp of the reference scan, s
  double t2 = 0.0;
  Pose2 delta;      // true pose at t2 in the frame of the robot at t1
};

// Reads `t1 t2 dx dy dz droll dpitch dyaw` lines ('#' comments); errors name file and line.
Result<std::vector<Relation>> ReadRelations(const std::filesystem::path& path);

struct TimedPose {
  double t = 0.0;  // s
  Pose2 pose;
};

// A TUM trajectory file as planar timed poses (what both trajectory scores take); errors name the file.
Result<std::vector<TimedPose>> ReadTimedTrajectory(const std::filesystem::path& path);

struct RelationsMetricOptions {
  // A trajectory pose this close to a relation time is used as is (README's bridging rule).
  double match_tolerance = 0.1;  // s
};

struct MeanStd {
  double mean = 0.0;
  double stddev = 0.0;  // population standard deviation (the benchmark's convention)
  // Mean and standard deviation of `values`; zeros when empty.
  static MeanStd Of(const std::vector<double>& values);
};

struct RelationsReport {
  int relations = 0;
  int ends_bridged = 0;          // relation ends carried from the nearest pose with raw odometry
  MeanStd translation;           // m
  MeanStd translation_squared;   // m^2
  MeanStd rotation;              // deg
  MeanStd rotation_squared;      // deg^2
  double max_translation = 0.0;  // m
};

// Pose lookup (README): a trajectory pose within match_tolerance of the relation time is used;
// otherwise the nearest trajectory pose (time ts) is carried to t by the raw-odometry increment
// odom(ts)^-1 odom(t), both taken nearest in time from `odometry`. With `odometry` empty, ends that
// need bridging are an error.
Result<RelationsReport> EvaluateRelations(const std::vector<TimedPose>& trajectory,
                                          const std::vector<Relation>& relations,
                                          const std::vector<TimedPose>& odometry,
                                          const RelationsMetricOptions& options = {});

// How consistent the ground truth is with itself. The relations were made by aligning scan pairs, each
// on its own, so where three of them close a triangle (a->b, b->c and a->c all given) the composition
// d(a,b) d(b,c) should equal d(a,c); what it misses by is the relations' own error. With independent
// errors of equal spread per relation, a triangle's residual is sqrt(3) times one relation's error,
// so no trajectory can score much below mean residual / sqrt(3) on relations like these: a floor for
// reading the metric (the triangles are mostly two loop-closing relations and a short one).
struct RelationsConsistency {
  int triangles = 0;
  MeanStd translation;  // m, ||xy of d(a,b) d(b,c) - xy of d(a,c)|| per triangle
  MeanStd rotation;     // deg
  double per_relation_translation() const { return translation.mean / std::sqrt(3.0); }
};

// Relation ends are the same scan when their times differ by less than `time_tolerance` (s); a pair
// given more than once counts once (its first line).
RelationsConsistency CheckRelationsConsistency(const std::vector<Relation>& relations, double time_tolerance = 1e-3);

}  // namespace semnav::slam
