#include "semnav/slam/likelihood_field.h"

#include <cmath>

#include "semnav/grid/distance_transform.h"

namespace semnav::slam {

std::uint8_t FieldByte(double distance, const LikelihoodFieldOptions& options) {
  if (!(distance <= options.max_distance)) return 0;
  return static_cast<std::uint8_t>(
      std::lround(255.0 * std::exp(-0.5 * distance * distance / (options.sigma * options.sigma))));
}

LikelihoodField::LikelihoodField(const Eigen::Vector2d& origin, double resolution, int width, int height)
    : origin_(origin),
      resolution_(resolution),
      width_(width),
      height_(height),
      values_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0) {}

LikelihoodField LikelihoodField::FromOccupancyGrid(const grid::OccupancyGrid& grid,
                                                   const LikelihoodFieldOptions& options) {
  const cv::Mat distances = grid::DistanceToOccupied(grid);
  if (distances.empty()) return LikelihoodField(grid.origin(), grid.resolution(), 0, 0);
  return FromDistances(distances.ptr<float>(0), grid.width(), grid.height(), grid.origin(), grid.resolution(),
                       options);
}

LikelihoodField LikelihoodField::FromDistances(const float* distances, int width, int height,
                                               const Eigen::Vector2d& origin, double resolution,
                                               const LikelihoodFieldOptions& options) {
  LikelihoodField field(origin, resolution, width, height);
  // A lookup table over distance in 1/16 cell steps: exp() once per table entry, not per cell.
  const int steps = static_cast<int>(std::ceil(options.max_distance / resolution * 16.0)) + 1;
  std::vector<std::uint8_t> table(static_cast<std::size_t>(steps) + 1);
  for (int i = 0; i <= steps; ++i) table[static_cast<std::size_t>(i)] = FieldByte(i * resolution / 16.0, options);
  const std::size_t n = field.values_.size();
  for (std::size_t i = 0; i < n; ++i) {
    const double d = distances[i];
    if (!(d <= options.max_distance)) continue;
    field.values_[i] = table[static_cast<std::size_t>(std::lround(d / resolution * 16.0))];
  }
  return field;
}

double LikelihoodField::Evaluate(const Eigen::Vector2d& w, Eigen::Vector2d* gradient) const {
  // Continuous cell coordinates with cell centres at integers.
  const double u = (w.x() - origin_.x()) / resolution_ - 0.5;
  const double v = (w.y() - origin_.y()) / resolution_ - 0.5;
  const double fu = std::floor(u);
  const double fv = std::floor(v);
  const int x0 = static_cast<int>(fu);
  const int y0 = static_cast<int>(fv);
  const double ax = u - fu;
  const double ay = v - fv;
  constexpr double kScale = 1.0 / 255.0;
  const double f00 = Cell(x0, y0) * kScale;
  const double f10 = Cell(x0 + 1, y0) * kScale;
  const double f01 = Cell(x0, y0 + 1) * kScale;
  const double f11 = Cell(x0 + 1, y0 + 1) * kScale;
  if (gradient != nullptr) {
    (*gradient)(0) = ((1.0 - ay) * (f10 - f00) + ay * (f11 - f01)) / resolution_;
    (*gradient)(1) = ((1.0 - ax) * (f01 - f00) + ax * (f11 - f10)) / resolution_;
  }
  return (1.0 - ay) * ((1.0 - ax) * f00 + ax * f10) + ay * ((1.0 - ax) * f01 + ax * f11);
}

}  // namespace semnav::slam
