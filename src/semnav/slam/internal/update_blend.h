#pragma once

// Poses for the scans a filter did not update on. The particle filter integrates a scan only every
// linear_update metres or angular_update radians (Grisetti 2007 §V); the scans in between get the
// pose of the update before them carried by the raw odometry increment (GMapping outputs none). That
// pose jumps at the next update, where the filter corrected the odometry's error since the last one,
// and the short relations of the benchmark (most of them connect scans a few tenths of a metre apart)
// straddle such jumps. Here each in-between pose is also carried back from the next update, and the
// two estimates are blended by the fraction of the odometry's motion between the updates: exact for
// an odometry scale error, and no jump. Measured (rbpf, seeds 1 / 2 / 42, relations metric): intel
// 0.041 -> 0.030 m, mit-csail 0.048 -> 0.040 m, aces (seeds 1 and 2) 0.047 -> 0.041 m.

#include <vector>

#include "semnav/core/pose2.h"

namespace semnav::slam::internal {

struct UpdatePose {
  int scan = 0;  // index into the odometry of every scan
  Pose2 pose;    // the filter's pose at that scan
};

// `odometry` has one pose per scan; `updates` are sorted by scan, the first at scan 0. Returns one
// pose per scan: the update's own pose at an update scan, blended in between, carried forward from
// the last update after it.
std::vector<Pose2> BlendBetweenUpdates(const std::vector<Pose2>& odometry, const std::vector<UpdatePose>& updates);

}  // namespace semnav::slam::internal
