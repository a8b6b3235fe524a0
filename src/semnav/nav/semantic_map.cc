#include "semnav/nav/semantic_map.h"

#include <cmath>

namespace semnav::nav {

bool SemanticObject::FootprintContains(const Eigen::Vector2d& p, double margin) const {
  const Eigen::Vector2d d = p - position.head<2>();
  const double c = std::cos(yaw);
  const double s = std::sin(yaw);
  const double along = c * d.x() + s * d.y();
  const double across = -s * d.x() + c * d.y();
  return std::abs(along) <= 0.5 * size.x() + margin && std::abs(across) <= 0.5 * size.y() + margin;
}

}  // namespace semnav::nav
