#include "semnav/slam/relations_metric.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <utility>

#include "semnav/io/numeric_table.h"
#include "semnav/io/tum_trajectory.h"

namespace semnav::slam {
namespace {

// Poses sorted by time for nearest-time lookup (the Intel log's timestamps are not monotonic in file
// order, so the input order cannot be used). Stable: among equal times the first in file order wins.
class TimeIndex {
 public:
  explicit TimeIndex(const std::vector<TimedPose>& poses) : poses_(poses) {
    std::stable_sort(poses_.begin(), poses_.end(), [](const TimedPose& a, const TimedPose& b) { return a.t < b.t; });
  }
  bool empty() const { return poses_.empty(); }
  const TimedPose& Nearest(double t) const {
    auto it = std::lower_bound(poses_.begin(), poses_.end(), t, [](const TimedPose& p, double v) { return p.t < v; });
    if (it == poses_.end()) return poses_.back();
    if (it == poses_.begin()) return *it;
    const auto before = std::prev(it);
    return (t - before->t) <= (it->t - t) ? *before : *it;
  }

 private:
  std::vector<TimedPose> poses_;
};

}  // namespace

MeanStd MeanStd::Of(const std::vector<double>& values) {
  MeanStd s;
  if (values.empty()) return s;
  double sum = 0.0;
  for (double v : values) sum += v;
  s.mean = sum / static_cast<double>(values.size());
  double var = 0.0;
  for (double v : values) var += (v - s.mean) * (v - s.mean);
  s.stddev = std::sqrt(var / static_cast<double>(values.size()));
  return s;
}

Result<std::vector<TimedPose>> ReadTimedTrajectory(const std::filesystem::path& path) {
  auto stamped = io::ReadTumTrajectory(path);
  if (!stamped.ok()) return stamped.error();
  std::vector<TimedPose> poses;
  poses.reserve(stamped->size());
  for (const auto& p : *stamped) poses.push_back({p.stamp.seconds(), p.pose.ToPose2()});
  return poses;
}

Result<std::vector<Relation>> ReadRelations(const std::filesystem::path& path) {
  auto rows = io::ReadNumericTable(path, 8, "t1 t2 dx dy dz droll dpitch dyaw");
  if (!rows.ok()) return rows.error();
  if (rows->empty()) return MakeError(ErrorCode::kParseError, "no relations in the file").WithFile(path.string());
  std::vector<Relation> relations;
  relations.reserve(rows->size());
  for (const io::NumericRow& row : *rows) {
    const std::vector<double>& v = row.values;
    relations.push_back({v[0], v[1], Pose2(v[2], v[3], v[7])});
  }
  return relations;
}

Result<RelationsReport> EvaluateRelations(const std::vector<TimedPose>& trajectory,
                                          const std::vector<Relation>& relations,
                                          const std::vector<TimedPose>& odometry,
                                          const RelationsMetricOptions& options) {
  if (trajectory.empty()) return MakeError(ErrorCode::kInvalidArgument, "the trajectory has no poses");
  const TimeIndex slam(trajectory);
  const TimeIndex odom(odometry);
  RelationsReport report;
  const auto lookup = [&](double t) -> Result<Pose2> {
    const TimedPose& nearest = slam.Nearest(t);
    if (std::abs(nearest.t - t) <= options.match_tolerance) return nearest.pose;
    if (odom.empty()) {
      return MakeError(ErrorCode::kNotFound,
                       fmt::format("no trajectory pose within {} s of relation time {:.6f} and no odometry to "
                                   "bridge the gap (give the log)",
                                   options.match_tolerance, t));
    }
    ++report.ends_bridged;
    const Pose2 odom_at_slam = odom.Nearest(nearest.t).pose;
    const Pose2 odom_at_t = odom.Nearest(t).pose;
    return nearest.pose * odom_at_slam.between(odom_at_t);
  };
  std::vector<double> et, et2, er, er2;
  for (const Relation& r : relations) {
    auto p1 = lookup(r.t1);
    if (!p1.ok()) return p1.error();
    auto p2 = lookup(r.t2);
    if (!p2.ok()) return p2.error();
    const Pose2 d = p1->between(*p2);
    const double e_t = std::hypot(d.x() - r.delta.x(), d.y() - r.delta.y());
    const double e_r = RadToDeg(std::abs(WrapAngle(d.theta() - r.delta.theta())));
    et.push_back(e_t);
    et2.push_back(e_t * e_t);
    er.push_back(e_r);
    er2.push_back(e_r * e_r);
    report.max_translation = std::max(report.max_translation, e_t);
  }
  report.relations = static_cast<int>(relations.size());
  report.translation = MeanStd::Of(et);
  report.translation_squared = MeanStd::Of(et2);
  report.rotation = MeanStd::Of(er);
  report.rotation_squared = MeanStd::Of(er2);
  return report;
}

RelationsConsistency CheckRelationsConsistency(const std::vector<Relation>& relations, double time_tolerance) {
  // Scan ids: relation times sorted, neighbours closer than the tolerance merged.
  std::vector<double> times;
  for (const Relation& r : relations) {
    times.push_back(r.t1);
    times.push_back(r.t2);
  }
  std::sort(times.begin(), times.end());
  std::vector<double> firsts;  // the first time of each scan id
  for (double t : times) {
    if (firsts.empty() || t - firsts.back() >= time_tolerance) firsts.push_back(t);
  }
  const auto id = [&firsts](double t) {
    return static_cast<int>(std::upper_bound(firsts.begin(), firsts.end(), t) - firsts.begin()) - 1;
  };
  std::map<std::pair<int, int>, Pose2> given;  // (id of t1, id of t2) -> delta, first occurrence
  std::map<int, std::vector<int>> successors;
  for (const Relation& r : relations) {
    const std::pair<int, int> key{id(r.t1), id(r.t2)};
    if (key.first == key.second || !given.emplace(key, r.delta).second) continue;
    successors[key.first].push_back(key.second);
  }
  std::vector<double> translation, rotation;
  for (const auto& [ac, d_ac] : given) {
    for (int b : successors[ac.first]) {
      const auto bc = given.find({b, ac.second});
      if (b == ac.second || bc == given.end()) continue;
      const Pose2 composed = given.at({ac.first, b}) * bc->second;
      translation.push_back((composed.translation() - d_ac.translation()).norm());
      rotation.push_back(RadToDeg(std::abs(WrapAngle(composed.theta() - d_ac.theta()))));
    }
  }
  return {static_cast<int>(translation.size()), MeanStd::Of(translation), MeanStd::Of(rotation)};
}

}  // namespace semnav::slam
