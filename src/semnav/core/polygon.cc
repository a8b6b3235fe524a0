#include "semnav/core/polygon.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace semnav {

bool PolygonContains(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& p) {
  if (polygon.size() < 3) return false;
  bool inside = false;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[j];
    // The edge straddles the horizontal line through p and crosses it to the right of p.
    if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x()) {
      inside = !inside;
    }
  }
  return inside;
}

double DistanceToPolygon(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& p) {
  if (polygon.empty()) return std::numeric_limits<double>::infinity();
  if (PolygonContains(polygon, p)) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const Eigen::Vector2d ab = polygon[i] - polygon[j];
    const double t = ab.squaredNorm() > 0 ? std::clamp((p - polygon[j]).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
    best = std::min(best, (p - (polygon[j] + t * ab)).norm());
  }
  return best;
}

}  // namespace semnav
