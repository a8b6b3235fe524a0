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
// over to the likelihood field of Thrun et al. §6.4). With `sub_cell_field` each occupied cell's
// kernel is centred on the mean of the beam endpoints that fell into it (a running sum per hit cell)
// instead of on the cell centre, so d(w, c) above is the distance to where the surface was seen, not
// to a 5 cm lattice point: a wall 2 cm off the cell centres no longer pulls the scan 2 cm (the
// quantisation of the surface was a quarter of the front end's registration error,
// benchmarks/slam_registration_benchmark.cc). The field extends the grid by the kernel radius, so
// a wall at the grid's edge gets its whole kernel. When it is finished the field is
// recomputed from the final occupancy (so cells that later turned free, e.g. people walking by, no
// longer attract): the exact distance transform of the occupied cells, or with sub-cell kernels the
// maximum of the unweighted kernels at the mean hits (= the Gaussian of the distance to the nearest
// one); then it is cropped, and the log-odds grid and hit sums are freed.

#include <cstdint>
#include <memory>
#include <optional>
#include <unordered_map>
#include <vector>

#include <opencv2/core.hpp>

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
  // Kernels centred on the mean of the hits that fell into each occupied cell instead of the cell
  // centre (active and finished fields), see Submap.
  bool sub_cell_field = true;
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
  // Sub-cell kernel of value scale/256 * K(|q - centre|) at every field cell q near `centre` (world).
  void StampAt(const Eigen::Vector2d& centre, int scale);
  std::uint64_t HitKey(const CellIndex& cell) const;
  // Where the kernel of an occupied cell is centred: the mean hit, or the cell centre.
  Eigen::Vector2d KernelCentre(const CellIndex& cell) const;
  void FinishSubCell(const std::vector<cv::Point>& occupied);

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
  int field_margin_ = 0;  // cells the field extends beyond the grid on each side (kernel radius + 1)
  // Sum of the hit points per occupied cell, keyed by the world-aligned cell (HitKey): sparse, only
  // the cells hit so far (a few thousand per submap); freed by Finish().
  struct HitSum {
    double x = 0.0;
    double y = 0.0;
    int n = 0;
  };
  std::unordered_map<std::uint64_t, HitSum> hits_;
  // Field byte by squared distance in cells, in 1/kSquaredSteps steps (sub-cell stamps).
  static constexpr int kSquaredSteps = 64;
  std::vector<std::uint8_t> by_squared_distance_;
  int num_scans_ = 0;
  bool finished_ = false;
};

}  // namespace semnav::slam::internal
