#pragma once

// World <-> grid cell indices. Seed 000 eq. 10 writes x_g = int(x_w / resolution); truncation maps
// both -0.03 m and +0.03 m to cell 0, so semnav uses floor: cell i covers [origin + i r, origin + (i+1) r).

#include <Eigen/Core>
#include <cmath>
#include <compare>
#include <cstddef>
#include <functional>

namespace semnav {

struct CellIndex {
  int x = 0;  // column (along world x)
  int y = 0;  // row (along world y)
  auto operator<=>(const CellIndex&) const = default;
};

// The cell that contains world point `p` for a grid whose cell (0, 0) has its lower-left corner at
// `origin`.
inline CellIndex CellIndexFromWorld(const Eigen::Vector2d& p, const Eigen::Vector2d& origin, double resolution) {
  return {static_cast<int>(std::floor((p.x() - origin.x()) / resolution)),
          static_cast<int>(std::floor((p.y() - origin.y()) / resolution))};
}

// Centre of a cell in world coordinates.
inline Eigen::Vector2d CellCenterToWorld(const CellIndex& cell, const Eigen::Vector2d& origin, double resolution) {
  return {origin.x() + (cell.x + 0.5) * resolution, origin.y() + (cell.y + 0.5) * resolution};
}

struct CellIndexHash {
  std::size_t operator()(const CellIndex& c) const noexcept {
    return std::hash<long long>()((static_cast<long long>(c.x) << 32) ^ static_cast<unsigned int>(c.y));
  }
};

}  // namespace semnav
