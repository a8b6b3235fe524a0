#include "semnav/slam/odometry_interpolator.h"

#include <algorithm>
#include <cmath>
#include <vector>
#include <utility>

namespace semnav::slam {

Status OdometryInterpolationOptions::Validate() const {
  if (!std::isfinite(laser_latency) || laser_latency < 0.0) {
    return MakeError(ErrorCode::kInvalidArgument, "must be >= 0").WithField("laser_latency");
  }
  if (!(max_gap > 0.0) || !std::isfinite(max_gap)) {
    return MakeError(ErrorCode::kInvalidArgument, "must be > 0").WithField("max_gap");
  }
  return Status::Ok();
}

void OdometryInterpolator::AddOdometry(const Time& stamp, const Pose2& pose) {
  const Stamped next{stamp, pose};
  while (!pending_.empty()) {
    Resolve(&pending_.front(), next);
    ready_.push_back(std::move(pending_.front()));
    pending_.pop_front();
  }
  history_.push_back(next);
  if (history_.size() > 3) history_.pop_front();
}

void OdometryInterpolator::AddScan(const io::CarmenLaser& scan) {
  // Without an earlier ODOM line there is nothing to interpolate from.
  if (!options_.enabled || history_.empty()) {
    ready_.push_back(scan);
  } else {
    pending_.push_back(scan);
  }
}

void OdometryInterpolator::Flush() {
  while (!pending_.empty()) {
    ready_.push_back(std::move(pending_.front()));
    pending_.pop_front();
  }
}

bool OdometryInterpolator::Pop(io::CarmenLaser* out) {
  if (ready_.empty()) return false;
  *out = std::move(ready_.front());
  ready_.pop_front();
  return true;
}

void OdometryInterpolator::Resolve(io::CarmenLaser* scan, const Stamped& next) const {
  const Stamped& prev = history_.back();
  // Only the stale-copy case: the embedded pose is the previous ODOM pose.
  if (!scan->odom_pose.isApprox(prev.pose, 1e-6)) return;
  const Time target = Time::FromSeconds(scan->scan.header.stamp.seconds() - options_.laser_latency);
  // The bracketing pair among the last ODOM lines and `next`, in file order; stamps must increase.
  std::vector<Stamped> chain(history_.begin(), history_.end());
  chain.push_back(next);
  for (std::size_t i = chain.size() - 1; i >= 1; --i) {
    const Stamped& a = chain[i - 1];
    const Stamped& b = chain[i];
    const double span = b.stamp - a.stamp;
    if (!(span > 0.0) || span > options_.max_gap) return;
    if (target >= a.stamp || i == 1) {
      const double u = std::clamp((target - a.stamp) / span, 0.0, 1.0);
      scan->odom_pose = Pose2::Interpolate(a.pose, b.pose, u);
      return;
    }
  }
}

}  // namespace semnav::slam
