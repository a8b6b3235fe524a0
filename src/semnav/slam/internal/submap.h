#pragma once

// A submap of graph SLAM (Hess et al. 2016, §IV): a local occupancy grid built from a few dozen
// consecutive scans at their front-end (local frame) poses, plus the likelihood field the next scans
// are matched against. While a submap is active its field is updated incrementally: each cell that
// becomes occupied stamps its Gaussian kernel into the field (a windowed exact distance transform,
// cheaper than recomputing the whole transform after every scan). With
// `field_by_occupancy` the kernel is scaled by the cell's occupancy probability,
//   f(w) = max_c P(c occupied) exp(-d(w, c)^2 / 2 sigma^2),
// re-stamped as the probability grows: a cell hit once (a noisy return beside the wall, something
// passing by) attracts less than one hit by every scan, so the field's ridge follows the surface the
// scans agree on instead of a plateau as wide as the scatter of the returns (the probability grid of
// Hess et al. §IV, whose scan matcher maximises the occupancy probability at the points, carried
// over to the likelihood field of Thrun et al. §6.4). When it is finished the field is
// recomputed from the final occupancy through the exact distance transform (so cells that later
// turned free, e.g. people walking by, no longer attract), cropped, and the log-odds grid is freed.

#include <memory>
#include <optional>
#include <vector>

#include "semnav/core/pose2.h"
#include "semnav/grid/occupancy_grid.h"
#include "semnav/grid/scan_insertion.h"
#include "semnav/messages/laser_scan.h"
#include "semnav/slam/likelihood_field.h"
#include "semnav/slam/scan_matcher.h"

namespace semnav::slam::internal {

struct SubmapOptions {
  grid::OccupancyGridOptions grid;
  grid::ScanInsertionOptions insertion;
  LikelihoodFieldOptions field;
  bool field_by_occupancy = true;  // scale the active field's kernels by P(occupied), see above
};

class Submap {
 public:
  // `anchor` = local-frame pose of the submap's first node: the submap's frame in the pose graph.
  Submap(const Pose2& anchor, const SubmapOptions& options);

  const Pose2& anchor() const { return anchor_; }
  int num_scans() const { return num_scans_; }
  bool finished() const { return finished_; }

  // Ray-casts `scan` taken at T_local_laser into the grid and updates the field.
  void Insert(const msg::LaserScan& scan, const Pose2& T_local_laser);
  // Final exact field; frees the grid.
  void Finish();

  // Field over local-frame coordinates.
  const LikelihoodField& field() const { return field_; }
  // Branch-and-bound pyramid of the (finished) field, built on first use.
  const FieldPyramid& Pyramid(int levels);
  void DropPyramid() { pyramid_.reset(); }
  bool has_pyramid() const { return pyramid_ != nullptr; }
  std::size_t MemoryBytes() const;

 private:
  void SyncFieldBounds();
  void Stamp(const CellIndex& cell);

  Pose2 anchor_;
  SubmapOptions options_;
  std::optional<grid::OccupancyGrid> grid_;
  LikelihoodField field_;
  std::unique_ptr<FieldPyramid> pyramid_;
  struct KernelCell {
    int dx, dy;
    std::uint8_t value;
  };
  std::vector<KernelCell> kernel_;
  int num_scans_ = 0;
  bool finished_ = false;
};

}  // namespace semnav::slam::internal
