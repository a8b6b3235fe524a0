#pragma once

// Likelihood field of an occupancy map (Thrun, Burgard, Fox 2005, §6.4): the probability of a beam
// endpoint at point w is a Gaussian of the distance from w to the nearest occupied cell,
//   f(w) = exp(-d(w)^2 / (2 sigma^2)),
// with d from an exact Euclidean distance transform (grid::EuclideanDistanceTransform). Values are
// stored as bytes (f * 255): a field costs one byte per cell, which keeps hundreds of submap fields in
// memory; bilinear interpolation makes f and its gradient continuous for Gauss-Newton refinement.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "semnav/grid/occupancy_grid.h"

namespace semnav::slam {

struct LikelihoodFieldOptions {
  // Standard deviation of the beam endpoint model (m); sets the width of the basin of attraction.
  double sigma = 0.05;
  // Cells farther than this from any obstacle get f = 0 (m); 3 sigma loses nothing at byte precision.
  double max_distance = 0.2;
};

class LikelihoodField {
 public:
  LikelihoodField() = default;
  // An all-zero field covering width x height cells, cell (0, 0) at `origin`.
  LikelihoodField(const Eigen::Vector2d& origin, double resolution, int width, int height);

  // From the occupied cells of a grid, through the exact distance transform.
  static LikelihoodField FromOccupancyGrid(const grid::OccupancyGrid& grid, const LikelihoodFieldOptions& options);
  // From a CV_32FC1 distance map in metres whose cell (0, 0) is at `origin`.
  static LikelihoodField FromDistances(const float* distances, int width, int height, const Eigen::Vector2d& origin,
                                       double resolution, const LikelihoodFieldOptions& options);

  int width() const { return width_; }
  int height() const { return height_; }
  double resolution() const { return resolution_; }
  const Eigen::Vector2d& origin() const { return origin_; }
  bool empty() const { return values_.empty(); }
  std::size_t MemoryBytes() const { return values_.capacity(); }

  // Raw byte value of a cell (0 outside).
  std::uint8_t Cell(int x, int y) const {
    return (x < 0 || y < 0 || x >= width_ || y >= height_) ? 0 : values_[static_cast<std::size_t>(y) * width_ + x];
  }
  std::uint8_t& MutableCell(int x, int y) { return values_[static_cast<std::size_t>(y) * width_ + x]; }
  const std::vector<std::uint8_t>& values() const { return values_; }

  // f(w) in [0, 1], bilinear between cell centres; `gradient` (df/dw, 1/m) if non-null.
  double Evaluate(const Eigen::Vector2d& w, Eigen::Vector2d* gradient = nullptr) const;

 private:
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
  double resolution_ = 0.05;
  int width_ = 0;
  int height_ = 0;
  std::vector<std::uint8_t> values_;
};

// Byte value of the field at distance d (m): round(255 exp(-d^2 / 2 sigma^2)), 0 beyond max_distance.
std::uint8_t FieldByte(double distance, const LikelihoodFieldOptions& options);

}  // namespace semnav::slam
