#include "semnav/nav/cost_field.h"

#include <fmt/format.h>

namespace semnav::nav {

Result<CostField> CostField::Compute(const Costmap& costmap, const Pose2& start, const PlannerOptions& options) {
  if (Status s = options.Validate(); !s.ok()) return s.error();
  // The goal check of CheckEndpoints is irrelevant here: check the start against itself.
  if (Status s = CheckEndpoints(costmap, start, start); !s.ok()) return s.error();
  const std::size_t s_index = costmap.Index(costmap.WorldToCell(start.translation()));
  return CostField(costmap, start, internal::GridSearch(costmap, s_index, std::nullopt, false, options.cost_weight));
}

Path CostField::PathTo(const Pose2& goal) const {
  const CellIndex g = costmap_->WorldToCell(goal.translation());
  SEMNAV_CHECK(Reachable(g), "CostField::PathTo needs a reachable goal");
  Path path;
  path.cells = internal::TracePath(*costmap_, search_, costmap_->Index(g));
  path.poses = PosesAlong(*costmap_, path.cells, start_, goal);
  path.cost = Cost(g);
  path.length_m = PolylineLength(path.poses);
  path.expanded = search_.expanded;
  return path;
}

}  // namespace semnav::nav
