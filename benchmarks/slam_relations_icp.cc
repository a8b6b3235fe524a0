// Diagnostic: do the benchmark's SHORT relations (|t2 - t1| < 10 s) follow from a precise alignment of
// their two scans? For each, a point-to-line ICP (the scan at t2 onto the lines of the scan at t1)
// is run from several initial guesses and scored against the relation like a trajectory would be
// (e_t = |d.xy - d*.xy|, the Kuemmerle et al. 2009 metric), next to the raw odometry and a SLAM
// trajectory. If ICP started AT the relation drifts away from it, the two scans do not support the
// relation at that precision, and no front end can reproduce it from these scans.
//
// ICP (hand-rolled: 180-361 points per scan need no library, and OpenCV/Eigen have no 2-D
// point-to-line ICP): target normals from PCA of the +-4 scan-order neighbours within
// max(0.15 m, 5 % of the range) (kept only where the neighbourhood is a line), nearest target point
// within a gate shrinking from 0.5 to 0.3 m, the 80 % smallest residuals kept, Huber weights (1 cm),
// Gauss-Newton on (x, y, theta), up to 60 iterations; no-return readings and ranges > 30 m dropped
// (the graph front end's max_range). "Odometry" is the pose embedded in each FLASER line.
//
// Columns: all short relations; those whose translation equals the raw FLASER odometry's to < 0.5 mm
// (their translation IS the odometry: aces 466 of 1178, intel 380 of 1770, mit-csail 534 of 1044)
// and the rest; the halves with less / more scan information along the relation's direction (the
// translation block of the ICP-from-SLAM Hessian, rotation marginalised, split at the median).
//
// Measured 2026-12-14 10:20 UTC (build/release, load ~3; SLAM = the trajectory of
// `semnav slam LOG --trajectory T` in the default graph mode at commit 80a8266, which scores aces 0.0343,
// intel 0.0174, mit-csail 0.0278 m over all relations). Mean e_t (m) over the short relations:
//   | estimate                       | aces all | odo-exact | others | less info | more info | intel  | mit-csail |
//   | raw odometry (FLASER pose)     | 0.0374   | 0.0000    | 0.0619 | 0.0430    | 0.0318    | 0.0235 | 0.0326    |
//   | SLAM trajectory                | 0.0330   | 0.0191    | 0.0421 | 0.0405    | 0.0255    | 0.0138 | 0.0257    |
//   | ICP from odometry              | 0.0381   | 0.0202    | 0.0498 | 0.0480    | 0.0282    | 0.0130 | 0.0296    |
//   | ICP from SLAM                  | 0.0358   | 0.0221    | 0.0448 | 0.0454    | 0.0263    | 0.0121 | 0.0254    |
//   | ICP from SLAM, t1 + 3 before   | 0.0347   | 0.0213    | 0.0435 | 0.0429    | 0.0265    | 0.0128 | 0.0255    |
//   | SLAM + 0.3 (ICP - SLAM)        | 0.0329   | 0.0188    | 0.0421 | 0.0408    | 0.0250    | 0.0126 | 0.0251    |
//   | ICP from the relation itself   | 0.0258   | 0.0184    | 0.0307 | 0.0285    | 0.0231    | 0.0110 | 0.0231    |
//   | ICP forward vs backward (self) | 0.0165   | 0.0153    | 0.0173 | 0.0239    | 0.0091    | 0.0058 | 0.0051    |
// Reading: on aces no ICP variant beats the SLAM trajectory (its submap + odometry prior + graph), and
// even ICP started AT the relation settles 0.026 m away from it on average (intel 0.011, mit-csail
// 0.023, where ICP is self-consistent to 5 mm): the relations are not the alignment of their two scans
// at the centimetre level. A fifth to a half of the short relations carry the raw odometry's
// translation exactly (to < 0.5 mm; not its rotation), where the scans put the pose 1.5-2 cm elsewhere.
// Over all 1279 aces relations (MAX_DT 1e9) ICP from SLAM scores 0.0378 against SLAM's 0.0343: it does
// not improve the long (loop-closure) relations either. On intel ICP from SLAM is 12 % better than
// SLAM on the short relations (intel already meets its target).
// CPU: 16 / 14 / 42 s user for aces / intel / mit-csail (brute-force nearest neighbours).
//
// Plain main(); usage: slam_relations_icp LOG RELATIONS TRAJECTORY [MAX_DT (s, default 10)]

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include "semnav/io/carmen_log.h"
#include "semnav/slam/relations_metric.h"

namespace {

using namespace semnav;
using namespace semnav::slam;

constexpr double kMaxRange = 30.0;  // m, as GraphSlamOptions::max_range

struct Cloud {
  std::vector<Eigen::Vector2d> points;
  std::vector<Eigen::Vector2d> normals;  // zero where the neighbourhood is not a line
};

// Unit normal of the points of `cloud` near index i (scan order), or zero.
Eigen::Vector2d LineNormal(const std::vector<Eigen::Vector2d>& p, int i) {
  const int m = static_cast<int>(p.size());
  const double radius = std::max(0.15, 0.05 * p[i].norm());
  std::vector<Eigen::Vector2d> near;
  for (int j = std::max(0, i - 4); j <= std::min(m - 1, i + 4); ++j) {
    if ((p[j] - p[i]).norm() < radius) near.push_back(p[j]);
  }
  if (near.size() < 3) return Eigen::Vector2d::Zero();
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& q : near) mean += q;
  mean /= static_cast<double>(near.size());
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (const auto& q : near) cov += (q - mean) * (q - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(cov);
  if (eigen.eigenvalues()(0) > 0.1 * eigen.eigenvalues()(1)) return Eigen::Vector2d::Zero();
  return eigen.eigenvectors().col(0);
}

Cloud MakeCloud(const msg::LaserScan& scan) {
  Cloud cloud;
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    if (!scan.IsHit(i) || scan.ranges[i] > kMaxRange) continue;
    const double a = scan.BeamAngle(i);
    cloud.points.emplace_back(scan.ranges[i] * std::cos(a), scan.ranges[i] * std::sin(a));
  }
  for (std::size_t i = 0; i < cloud.points.size(); ++i)
    cloud.normals.push_back(LineNormal(cloud.points, static_cast<int>(i)));
  return cloud;
}

// Appends `other` placed by T_this_other.
void Append(const Cloud& other, const Pose2& T_this_other, Cloud* cloud) {
  for (std::size_t i = 0; i < other.points.size(); ++i) {
    cloud->points.push_back(T_this_other * other.points[i]);
    cloud->normals.push_back(T_this_other.rotation() * other.normals[i]);
  }
}

struct IcpResult {
  Pose2 T_a_b;
  Eigen::Matrix3d hessian = Eigen::Matrix3d::Zero();
};

// One Gauss-Newton step of point-to-line ICP at T (b's points onto a's lines); false if too few
// correspondences.
bool IcpStep(const Cloud& a, const Cloud& b, double gate, IcpResult* r) {
  struct Pair {
    Eigen::Vector2d normal, point_b;
    double residual;
  };
  std::vector<Pair> pairs;
  for (const Eigen::Vector2d& pb : b.points) {
    const Eigen::Vector2d q = r->T_a_b * pb;
    int best = -1;
    double best_d2 = gate * gate;
    for (std::size_t i = 0; i < a.points.size(); ++i) {
      const double d2 = (a.points[i] - q).squaredNorm();
      if (d2 < best_d2) best_d2 = d2, best = static_cast<int>(i);
    }
    if (best < 0 || a.normals[best].isZero()) continue;
    pairs.push_back({a.normals[best], pb, a.normals[best].dot(q - a.points[best])});
  }
  if (pairs.size() < 10) return false;
  std::vector<double> abs_residuals;
  for (const Pair& p : pairs) abs_residuals.push_back(std::abs(p.residual));
  std::vector<double> sorted = abs_residuals;
  const std::size_t keep = sorted.size() * 8 / 10;
  std::nth_element(sorted.begin(), sorted.begin() + keep, sorted.end());
  const double c = std::cos(r->T_a_b.theta()), s = std::sin(r->T_a_b.theta());
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
  Eigen::Vector3d g = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    if (abs_residuals[k] > sorted[keep]) continue;
    const Pair& p = pairs[k];
    const Eigen::Vector2d dq_dtheta(-s * p.point_b.x() - c * p.point_b.y(), c * p.point_b.x() - s * p.point_b.y());
    const Eigen::Vector3d J(p.normal.x(), p.normal.y(), p.normal.dot(dq_dtheta));
    const double w = abs_residuals[k] < 0.01 ? 1.0 : 0.01 / abs_residuals[k];  // Huber, 1 cm
    H += w * J * J.transpose();
    g += w * J * p.residual;
  }
  const Eigen::Vector3d dx = -H.ldlt().solve(g);
  r->T_a_b = Pose2(r->T_a_b.x() + dx(0), r->T_a_b.y() + dx(1), r->T_a_b.theta() + dx(2));
  r->hessian = H;
  return dx.head<2>().norm() > 1e-6 || std::abs(dx(2)) > 1e-7;
}

// T_a_b such that a ~ T_a_b * b, from `guess`.
IcpResult Icp(const Cloud& a, const Cloud& b, const Pose2& guess) {
  IcpResult r{guess};
  double gate = 0.5;
  for (int it = 0; it < 60; ++it) {
    if (!IcpStep(a, b, gate, &r) && gate <= 0.3) break;
    gate = std::max(0.3, gate * 0.8);
  }
  return r;
}

// Index of the scan within 1 ms of t (sorted by stamp), or -1.
int NearestScan(const std::vector<io::CarmenLaser>& scans, double t) {
  const auto it = std::lower_bound(scans.begin(), scans.end(), t, [](const io::CarmenLaser& s, double v) {
    return s.scan.header.stamp.seconds() < v;
  });
  int best = -1;
  double best_dt = 1e-3;
  for (auto j = (it == scans.begin() ? it : it - 1); j != scans.end() && j <= it; ++j) {
    const double dt = std::abs(j->scan.header.stamp.seconds() - t);
    if (dt < best_dt) best_dt = dt, best = static_cast<int>(j - scans.begin());
  }
  return best;
}

struct Case {
  Relation relation;
  int i1 = 0, i2 = 0;
  Pose2 odometry, slam;  // estimated relations
  bool odometry_exact = false;
  double info_along = 0.0;
};

double TranslationError(const Pose2& d, const Relation& r) { return (d.translation() - r.delta.translation()).norm(); }

// The log's scans (sorted by stamp) with lazily built clouds, and the SLAM trajectory.
struct Data {
  std::vector<io::CarmenLaser> scans;
  std::vector<TimedPose> trajectory;  // sorted by time
  std::vector<Cloud> clouds;

  const Cloud& cloud(int i) {
    if (clouds[i].points.empty()) clouds[i] = MakeCloud(scans[i].scan);
    return clouds[i];
  }
  Pose2 SlamAt(double t) const {
    auto it =
        std::lower_bound(trajectory.begin(), trajectory.end(), t, [](const TimedPose& p, double v) { return p.t < v; });
    if (it == trajectory.end() || (it != trajectory.begin() && t - (it - 1)->t < it->t - t)) --it;
    return it->pose;
  }
};

std::vector<Case> ShortRelations(const std::vector<Relation>& relations, double max_dt, Data* data) {
  std::vector<Case> cases;
  for (const Relation& r : relations) {
    if (std::abs(r.t2 - r.t1) >= max_dt) continue;
    Case c;
    c.relation = r;
    c.i1 = NearestScan(data->scans, r.t1);
    c.i2 = NearestScan(data->scans, r.t2);
    if (c.i1 < 0 || c.i2 < 0) continue;
    c.odometry = data->scans[c.i1].odom_pose.between(data->scans[c.i2].odom_pose);
    c.slam = data->SlamAt(r.t1).between(data->SlamAt(r.t2));
    c.odometry_exact = TranslationError(c.odometry, r) < 5e-4;
    // Information along the relation's direction, rotation marginalised (Schur complement).
    const Eigen::Matrix3d H = Icp(data->cloud(c.i1), data->cloud(c.i2), c.slam).hessian;
    const Eigen::Matrix2d Htt =
        H.topLeftCorner<2, 2>() - H.topRightCorner<2, 1>() * H.bottomLeftCorner<1, 2>() / H(2, 2);
    const Eigen::Vector2d u = r.delta.translation().norm() > 1e-3 ? Eigen::Vector2d(r.delta.translation().normalized())
                                                                  : Eigen::Vector2d(1, 0);
    c.info_along = u.dot(Htt * u);
    cases.push_back(c);
  }
  return cases;
}

void PrintRow(const std::string& name, const std::vector<Case>& cases, double median_info,
              const std::function<double(const Case&)>& error) {
  double sums[5] = {0, 0, 0, 0, 0};
  int counts[5] = {0, 0, 0, 0, 0};
  for (const Case& c : cases) {
    const double e = error(c);
    const int groups[3] = {0, c.odometry_exact ? 1 : 2, c.info_along < median_info ? 3 : 4};
    for (int g : groups) sums[g] += e, ++counts[g];
  }
  fmt::print("| {:<42} |", name);
  for (int g = 0; g < 5; ++g) fmt::print(" {:.4f} ({}) |", sums[g] / std::max(1, counts[g]), counts[g]);
  fmt::print("\n");
}

void PrintTable(const std::vector<Case>& cases, Data* data) {
  std::vector<double> infos;
  for (const Case& c : cases) infos.push_back(c.info_along);
  std::nth_element(infos.begin(), infos.begin() + infos.size() / 2, infos.end());
  const double median = infos[infos.size() / 2];
  const auto icp_error = [data](const Case& c, const Pose2& guess) {
    return TranslationError(Icp(data->cloud(c.i1), data->cloud(c.i2), guess).T_a_b, c.relation);
  };
  fmt::print("| estimate | all short | odometry-exact | others | less info along | more info along |\n");
  fmt::print("|---|---|---|---|---|---|\n");
  PrintRow("raw odometry (FLASER pose)", cases, median,
           [](const Case& c) { return TranslationError(c.odometry, c.relation); });
  PrintRow("SLAM trajectory", cases, median, [](const Case& c) { return TranslationError(c.slam, c.relation); });
  PrintRow("ICP from odometry", cases, median, [&](const Case& c) { return icp_error(c, c.odometry); });
  PrintRow("ICP from SLAM", cases, median, [&](const Case& c) { return icp_error(c, c.slam); });
  PrintRow("ICP from SLAM, target t1 + 3 scans before", cases, median, [&](const Case& c) {
    Cloud target = data->cloud(c.i1);
    for (int k = 1; k <= 3 && c.i1 - k >= 0; ++k) {
      const double t = data->scans[c.i1 - k].scan.header.stamp.seconds();
      Append(data->cloud(c.i1 - k), data->SlamAt(c.relation.t1).between(data->SlamAt(t)), &target);
    }
    return TranslationError(Icp(target, data->cloud(c.i2), c.slam).T_a_b, c.relation);
  });
  // The two fused: SLAM's translation moved part of the way to ICP's.
  for (double w : {0.3, 0.5}) {
    PrintRow(fmt::format("SLAM + {} x (ICP from SLAM - SLAM)", w), cases, median, [&](const Case& c) {
      const Pose2 icp = Icp(data->cloud(c.i1), data->cloud(c.i2), c.slam).T_a_b;
      return TranslationError(Pose2(c.slam.translation() + w * (icp.translation() - c.slam.translation()), 0.0),
                              c.relation);
    });
  }
  PrintRow("ICP from the relation itself", cases, median,
           [&](const Case& c) { return icp_error(c, c.relation.delta); });
  // ICP's own precision: b onto a vs a onto b (inverted), both from SLAM; not an error vs the relation.
  PrintRow("|ICP(t1<-t2) - ICP(t2<-t1)^-1| (self-consistency)", cases, median, [&](const Case& c) {
    const Pose2 forward = Icp(data->cloud(c.i1), data->cloud(c.i2), c.slam).T_a_b;
    const Pose2 backward = Icp(data->cloud(c.i2), data->cloud(c.i1), c.slam.inverse()).T_a_b.inverse();
    return (forward.translation() - backward.translation()).norm();
  });
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    fmt::print(stderr, "usage: slam_relations_icp LOG RELATIONS TRAJECTORY [MAX_DT]\n");
    return 1;
  }
  Data data;
  data.scans = io::LoadScans(argv[1]);
  std::stable_sort(data.scans.begin(), data.scans.end(), [](const auto& x, const auto& y) {
    return x.scan.header.stamp.seconds() < y.scan.header.stamp.seconds();
  });
  data.clouds.resize(data.scans.size());
  data.trajectory = ReadTimedTrajectory(argv[3]).ValueOrThrow();
  std::sort(data.trajectory.begin(), data.trajectory.end(), [](const auto& x, const auto& y) { return x.t < y.t; });
  const double max_dt = argc > 4 ? std::atof(argv[4]) : 10.0;
  const std::vector<Case> cases = ShortRelations(ReadRelations(argv[2]).ValueOrThrow(), max_dt, &data);
  if (cases.empty()) {
    fmt::print(stderr, "slam_relations_icp: no relation shorter than {} s matches two scans of {}\n", max_dt, argv[1]);
    return 2;
  }
  fmt::print("{}: {} relations with |t2 - t1| < {} s; mean e_t in m (count)\n", argv[2], cases.size(), max_dt);
  PrintTable(cases, &data);
  return 0;
}
