#pragma once

// Background rejection for depths inside a detection box (used by the depth lookup and the box point
// cloud). Seed 001 removes background with LCCP on the 3D cloud and keeps the segment "at the centre
// of the box that occupies most of it"; a 1D depth histogram does the same job for one box at a
// fraction of the cost: the object is the nearest strong mode, the background a farther one.

#include <vector>

namespace semnav::projection::internal {

struct DepthInterval {
  double near = 0.0;
  double far = 0.0;
  bool Contains(double z) const { return z >= near && z < far; }
};

struct DepthClusterOptions {
  double bin_size = 0.05;        // m, histogram bin width
  // The object mode is the nearest bin holding at least this fraction of the fullest bin's count.
  double mode_fraction = 0.5;
  // The cluster grows from the mode over neighbouring bins holding at least this fraction of the
  // fullest bin's count, tolerating `max_gap_bins` weaker bins in a row.
  double grow_fraction = 0.08;
  int max_gap_bins = 1;
};

// The depth interval of the object's cluster among `depths` (all finite and > 0). Empty input gives
// an empty interval (near == far).
DepthInterval NearestDominantCluster(const std::vector<float>& depths, const DepthClusterOptions& options);

}  // namespace semnav::projection::internal
