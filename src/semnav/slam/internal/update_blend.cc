#include "semnav/slam/internal/update_blend.h"

#include <cmath>

#include "semnav/core/error.h"

namespace semnav::slam::internal {

std::vector<Pose2> BlendBetweenUpdates(const std::vector<Pose2>& odometry, const std::vector<UpdatePose>& updates) {
  SEMNAV_CHECK(!updates.empty() && updates.front().scan == 0, "the first update must be at scan 0");
  // The odometry's motion up to each scan: metres plus kTurnMetres per radian turned, so that a turn
  // on the spot between two updates is blended too.
  constexpr double kTurnMetres = 0.5;
  std::vector<double> travelled(odometry.size(), 0.0);
  for (std::size_t j = 1; j < odometry.size(); ++j) {
    const Pose2 d = odometry[j - 1].between(odometry[j]);
    travelled[j] = travelled[j - 1] + d.translation().norm() + kTurnMetres * std::abs(d.theta());
  }
  std::vector<Pose2> poses;
  poses.reserve(odometry.size());
  std::size_t k = 0;
  for (std::size_t j = 0; j < odometry.size(); ++j) {
    while (k + 1 < updates.size() && static_cast<std::size_t>(updates[k + 1].scan) <= j) ++k;
    const auto last = static_cast<std::size_t>(updates[k].scan);
    const Pose2 forward = updates[k].pose * odometry[last].between(odometry[j]);
    if (k + 1 >= updates.size() || j == last) {
      poses.push_back(forward);
      continue;
    }
    const auto next = static_cast<std::size_t>(updates[k + 1].scan);
    const Pose2 backward = updates[k + 1].pose * odometry[next].between(odometry[j]);
    const double span = travelled[next] - travelled[last];
    const double f = span > 0.0 ? (travelled[j] - travelled[last]) / span : 0.0;
    poses.push_back(Pose2::Interpolate(forward, backward, f));
  }
  return poses;
}

}  // namespace semnav::slam::internal
