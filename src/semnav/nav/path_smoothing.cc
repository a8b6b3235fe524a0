#include "semnav/nav/path_smoothing.h"

#include <cmath>
#include <limits>

namespace semnav::nav {
namespace {

// Midpoint-rule cost of one segment; +inf when a sample is not traversable.
double SegmentCost(const Costmap& costmap, const Eigen::Vector2d& a, const Eigen::Vector2d& b, double cost_weight) {
  const double length = (b - a).norm();
  if (length == 0.0) return 0.0;
  const double step = 0.25 * costmap.resolution();
  const int samples = std::max(1, static_cast<int>(std::ceil(length / step)));
  const double ds = length / samples;
  double cost = 0.0;
  for (int k = 0; k < samples; ++k) {
    const Eigen::Vector2d p = a + (b - a) * ((k + 0.5) / samples);
    const CellIndex c = costmap.WorldToCell(p);
    if (!costmap.IsTraversable(c)) return std::numeric_limits<double>::infinity();
    cost += ds * (1.0 + cost_weight * costmap.Cost(c) / static_cast<double>(kMaxNonObstacleCost));
  }
  return cost;
}

std::vector<Eigen::Vector2d> Points(const std::vector<Pose2>& poses) {
  std::vector<Eigen::Vector2d> points;
  points.reserve(poses.size());
  for (const Pose2& p : poses) points.push_back(p.translation());
  return points;
}

}  // namespace

Status PathSmoothingOptions::Validate() const {
  if (!(cost_weight >= 0.0) || !std::isfinite(cost_weight)) {
    return MakeError(ErrorCode::kInvalidArgument, "must be >= 0").WithField("cost_weight");
  }
  return Status::Ok();
}

double ContinuousPathCost(const Costmap& costmap, const std::vector<Eigen::Vector2d>& points, double cost_weight) {
  double cost = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) cost += SegmentCost(costmap, points[i - 1], points[i], cost_weight);
  return cost;
}

bool SegmentIsFree(const Costmap& costmap, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return std::isfinite(SegmentCost(costmap, a, b, 0.0));
}

Path SmoothPath(const Costmap& costmap, const Path& path, const PathSmoothingOptions& options) {
  const std::vector<Eigen::Vector2d> points = Points(path.poses);
  Path smoothed = path;
  smoothed.cells.clear();
  if (!options.enabled || points.size() <= 2) {
    smoothed.cost = ContinuousPathCost(costmap, points, options.cost_weight);
    return smoothed;
  }
  // prefix[i] = continuous cost of the original polyline up to point i, so the cost of the stretch
  // a..j being replaced is prefix[j] - prefix[a].
  std::vector<double> prefix(points.size(), 0.0);
  for (std::size_t i = 1; i < points.size(); ++i) {
    prefix[i] = prefix[i - 1] + SegmentCost(costmap, points[i - 1], points[i], options.cost_weight);
  }
  std::vector<Eigen::Vector2d> kept = {points.front()};
  double total = 0.0;
  std::size_t anchor = 0;
  while (anchor + 1 < points.size()) {
    std::size_t best = anchor + 1;
    double best_cost = prefix[best] - prefix[anchor];
    // Greedy: extend while the straight segment stays free and no dearer than the path it replaces.
    for (std::size_t j = anchor + 2; j < points.size(); ++j) {
      const double shortcut = SegmentCost(costmap, points[anchor], points[j], options.cost_weight);
      if (!(shortcut <= prefix[j] - prefix[anchor] + 1e-9)) break;
      best = j;
      best_cost = shortcut;
    }
    kept.push_back(points[best]);
    total += best_cost;
    anchor = best;
  }
  const Pose2& start = path.poses.front();
  const Pose2& goal = path.poses.back();
  smoothed.poses = PosesThrough(kept, start, goal);
  smoothed.cost = total;
  smoothed.length_m = PolylineLength(smoothed.poses);
  return smoothed;
}

}  // namespace semnav::nav
