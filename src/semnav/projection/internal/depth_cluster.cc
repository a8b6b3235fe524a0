#include "semnav/projection/internal/depth_cluster.h"

#include <algorithm>
#include <cmath>

namespace semnav::projection::internal {

DepthInterval NearestDominantCluster(const std::vector<float>& depths, const DepthClusterOptions& options) {
  if (depths.empty()) return {};
  const auto [min_it, max_it] = std::minmax_element(depths.begin(), depths.end());
  const double z0 = *min_it;
  const int bins = static_cast<int>(std::floor((*max_it - z0) / options.bin_size)) + 1;
  std::vector<int> count(static_cast<std::size_t>(bins), 0);
  for (float z : depths) ++count[static_cast<std::size_t>(std::floor((z - z0) / options.bin_size))];
  // Smooth with a [1 2 1] kernel so a mode split across two bins is not under-counted.
  std::vector<double> smooth(count.size(), 0.0);
  for (int i = 0; i < bins; ++i) {
    const double left = i > 0 ? count[i - 1] : 0.0;
    const double right = i + 1 < bins ? count[i + 1] : 0.0;
    smooth[i] = 0.25 * left + 0.5 * count[i] + 0.25 * right;
  }
  const double peak = *std::max_element(smooth.begin(), smooth.end());
  int mode = 0;
  while (smooth[mode] < options.mode_fraction * peak) ++mode;
  // Climb to the local maximum of the nearest strong mode.
  while (mode + 1 < bins && smooth[mode + 1] > smooth[mode]) ++mode;
  const double grow = options.grow_fraction * peak;
  auto extend = [&](int step) {
    int edge = mode;
    int gap = 0;
    for (int i = mode + step; i >= 0 && i < bins; i += step) {
      if (count[i] >= grow) {
        edge = i;
        gap = 0;
      } else if (++gap > options.max_gap_bins) {
        break;
      }
    }
    return edge;
  };
  const int first = extend(-1);
  const int last = extend(+1);
  return {z0 + first * options.bin_size, z0 + (last + 1) * options.bin_size};
}

}  // namespace semnav::projection::internal
