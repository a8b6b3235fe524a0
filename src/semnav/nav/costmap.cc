#include "semnav/nav/costmap.h"

#include <algorithm>
#include <cmath>

#include "semnav/grid/distance_transform.h"

namespace semnav::nav {

Status CostmapOptions::Validate() const {
  auto invalid = [](const char* field, const char* why) {
    return MakeError(ErrorCode::kInvalidArgument, why).WithField(field);
  };
  if (!(inscribed_radius >= 0.0) || !std::isfinite(inscribed_radius)) {
    return invalid("inscribed_radius", "must be >= 0");
  }
  if (!(inflation_radius >= inscribed_radius) || !std::isfinite(inflation_radius)) {
    return invalid("inflation_radius", "must be finite and >= inscribed_radius");
  }
  if (!(cost_scaling_factor > 0.0) || !std::isfinite(cost_scaling_factor)) {
    return invalid("cost_scaling_factor", "must be > 0");
  }
  if (unknown_cost < 0 || unknown_cost > kMaxNonObstacleCost) return invalid("unknown_cost", "must be in [0, 252]");
  return Status::Ok();
}

std::uint8_t Costmap::CostForDistance(double distance, const CostmapOptions& options) {
  if (distance <= 0.0) return kLethalCost;
  if (distance < options.inscribed_radius) return kInscribedCost;
  if (distance > options.inflation_radius) return kFreeCost;
  // Nav2 InflationLayer::computeCost: (INSCRIBED - 1) * exp(-k (d - r_inscribed)).
  const double factor = std::exp(-options.cost_scaling_factor * (distance - options.inscribed_radius));
  return static_cast<std::uint8_t>(static_cast<double>(kMaxNonObstacleCost) * factor);
}

Costmap::Costmap(const grid::OccupancyGrid& grid, const CostmapOptions& options)
    : options_(options),
      resolution_(grid.resolution()),
      origin_(grid.origin()),
      width_(grid.width()),
      height_(grid.height()) {
  const Status valid = options_.Validate();
  SEMNAV_CHECK(valid.ok(), valid.ok() ? "" : valid.error().ToString());
  const bool unknown_lethal = options_.unknown_policy == UnknownSpacePolicy::kLethal;
  distance_ = grid::EuclideanDistanceTransform(grid::ObstacleMask(grid, unknown_lethal), resolution_);
  const std::size_t n = static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_);
  costs_.assign(n, kFreeCost);
  unknown_.assign(n, 0);
  for (int y = 0; y < height_; ++y) {
    const float* row = distance_.ptr<float>(y);
    for (int x = 0; x < width_; ++x) {
      const std::size_t i = Index({x, y});
      std::uint8_t cost = CostForDistance(static_cast<double>(row[x]), options_);
      if (grid.State({x, y}) == grid::CellState::kUnknown) {
        unknown_[i] = 1;
        if (!unknown_lethal) cost = std::max(cost, static_cast<std::uint8_t>(options_.unknown_cost));
      }
      costs_[i] = cost;
    }
  }
}

}  // namespace semnav::nav
