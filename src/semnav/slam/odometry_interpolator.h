#pragma once

// Odometry at the time of each laser scan of a CARMEN log.
//
// A CARMEN FLASER line embeds the odometry pose that was the latest when the line was written: in
// the benchmark logs it is always exactly the pose of the preceding ODOM line, up to 0.36 s (aces)
// older than the scan's own ipc_timestamp, i.e. up to ~0.1 m stale at walking speed. The scan
// matcher's prior (and along a corridor the prior alone fixes the pose along it) then sits that far
// from where the scan was taken. This class replaces such a stale pose by the odometry interpolated
// at the scan time between the ODOM lines around the scan in file order (the ODOM stream is the
// finer-grained odometry source; the interpolation is the usual constant-velocity assumption
// between two odometry messages). A scan keeps its embedded pose when that pose is not the previous
// ODOM pose, when the ODOM stamps around it go backwards (intel's timestamps are not monotonic) or
// are too far apart, and at the end of the log.

#include <deque>

#include "semnav/core/error.h"
#include "semnav/core/pose2.h"
#include "semnav/core/time.h"
#include "semnav/io/carmen_log.h"

namespace semnav::slam {

struct OdometryInterpolationOptions {
  bool enabled = true;
  // The scan is taken this long before its stamp (s): transmission + logging delay of the laser.
  double laser_latency = 0.0;
  // ODOM lines farther apart than this (s) are not interpolated between.
  double max_gap = 0.5;

  Status Validate() const;
};

class OdometryInterpolator {
 public:
  explicit OdometryInterpolator(const OdometryInterpolationOptions& options) : options_(options) {}

  // Feed the log in file order.
  void AddOdometry(const Time& stamp, const Pose2& pose);
  void AddScan(const io::CarmenLaser& scan);
  // End of log: every pending scan is released with its embedded pose.
  void Flush();

  // The next scan whose odometry is settled, moved into *out; false when none is ready.
  bool Pop(io::CarmenLaser* out);

 private:
  struct Stamped {
    Time stamp;
    Pose2 pose;
  };
  void Resolve(io::CarmenLaser* scan, const Stamped& next) const;

  OdometryInterpolationOptions options_;
  std::deque<Stamped> history_;  // the last few ODOM lines, file order
  std::deque<io::CarmenLaser> pending_;  // scans after the last ODOM line
  std::deque<io::CarmenLaser> ready_;
};

}  // namespace semnav::slam
