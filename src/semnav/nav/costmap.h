#pragma once

// A 2D navigation costmap with Nav2's cost model (nav2_costmap_2d inflation layer):
//   d = 0 (an occupied cell)          -> 254 lethal
//   0 < d < inscribed_radius          -> 253 inscribed (the robot's footprint would overlap it)
//   inscribed_radius <= d <= inflation_radius -> 252 * exp(-cost_scaling_factor * (d - inscribed_radius))
//   d > inflation_radius              -> 0 free
// where d is the exact Euclidean distance (grid::EuclideanDistanceTransform) from the cell centre to
// the nearest occupied cell centre. Nav2 marks d <= inscribed_radius as inscribed; semnav uses the
// strict '<' so a cell exactly one robot radius from an obstacle (the footprint touches it without
// overlapping) is traversable, which is the same boundary the goal rule of seed 001 §D uses (a goal at
// least psi from any occupied cell).
//
// Unknown space has a policy: kLethal treats unknown cells as obstacles (they are inflated like
// walls: the robot never plans through or next to unexplored space); kCost gives them a fixed cost
// (they are not inflated), so plans may cut through unknown space at a penalty.

#include <Eigen/Core>
#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

#include "semnav/core/error.h"
#include "semnav/core/grid_index.h"
#include "semnav/grid/occupancy_grid.h"

namespace semnav::nav {

inline constexpr std::uint8_t kFreeCost = 0;
inline constexpr std::uint8_t kMaxNonObstacleCost = 252;
inline constexpr std::uint8_t kInscribedCost = 253;
inline constexpr std::uint8_t kLethalCost = 254;

enum class UnknownSpacePolicy { kLethal, kCost };

struct CostmapOptions {
  // Robot radius in metres (the inscribed radius of the footprint; psi of seed 001 §D).
  double inscribed_radius = 0.2;
  // Costs decay to 0 beyond this distance from an obstacle (Nav2 default 0.55 m).
  double inflation_radius = 0.55;
  // Exponential decay rate per metre (Nav2 default 10; smaller keeps the robot further from walls).
  double cost_scaling_factor = 10.0;
  UnknownSpacePolicy unknown_policy = UnknownSpacePolicy::kLethal;
  // Cost of an unknown cell under kCost (0..252).
  int unknown_cost = 200;

  Status Validate() const;
};

class Costmap {
 public:
  // Builds the costmap of `grid`. `options` must be valid (checked).
  Costmap(const grid::OccupancyGrid& grid, const CostmapOptions& options);

  const CostmapOptions& options() const { return options_; }
  double resolution() const { return resolution_; }
  const Eigen::Vector2d& origin() const { return origin_; }
  int width() const { return width_; }
  int height() const { return height_; }
  bool Contains(const CellIndex& c) const { return c.x >= 0 && c.y >= 0 && c.x < width_ && c.y < height_; }
  CellIndex WorldToCell(const Eigen::Vector2d& p) const { return CellIndexFromWorld(p, origin_, resolution_); }
  Eigen::Vector2d CellCenter(const CellIndex& c) const { return CellCenterToWorld(c, origin_, resolution_); }
  std::size_t Index(const CellIndex& c) const {
    return static_cast<std::size_t>(c.y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(c.x);
  }
  CellIndex CellOf(std::size_t index) const {
    return {static_cast<int>(index % static_cast<std::size_t>(width_)),
            static_cast<int>(index / static_cast<std::size_t>(width_))};
  }

  // Cost of a cell; lethal outside the map.
  std::uint8_t Cost(const CellIndex& c) const { return Contains(c) ? costs_[Index(c)] : kLethalCost; }
  const std::vector<std::uint8_t>& costs() const { return costs_; }
  // A cell the robot's centre may occupy: inside the map and cheaper than inscribed.
  bool IsTraversable(const CellIndex& c) const { return Cost(c) < kInscribedCost; }
  bool IsUnknown(const CellIndex& c) const { return Contains(c) && unknown_[Index(c)] != 0; }
  bool IsKnownFree(const CellIndex& c) const {
    return Contains(c) && unknown_[Index(c)] == 0 && Cost(c) != kLethalCost;
  }
  // Distance (m) from the cell centre to the nearest occupied cell of the grid (unknown cells count
  // as occupied under kLethal); +inf when there is none; 0 outside the map.
  double DistanceToObstacle(const CellIndex& c) const {
    return Contains(c) ? static_cast<double>(distance_.at<float>(c.y, c.x)) : 0.0;
  }

  // Nav2's cost for a distance (m) to the nearest obstacle, with these options.
  static std::uint8_t CostForDistance(double distance, const CostmapOptions& options);

 private:
  CostmapOptions options_;
  double resolution_ = 0.05;
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
  int width_ = 0;
  int height_ = 0;
  std::vector<std::uint8_t> costs_;
  std::vector<std::uint8_t> unknown_;
  cv::Mat distance_;  // CV_32FC1, metres
};

}  // namespace semnav::nav
