#include "semnav/slam/internal/submap.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "semnav/grid/distance_transform.h"

namespace semnav::slam::internal {

Submap::Submap(const Pose2& anchor, const SubmapOptions& options)
    : anchor_(anchor), options_(options), grid_(grid::OccupancyGrid(options.grid)) {
  const double res = options.grid.resolution;
  const int radius = static_cast<int>(std::floor(options.field.max_distance / res));
  for (int dy = -radius; dy <= radius; ++dy) {
    for (int dx = -radius; dx <= radius; ++dx) {
      const std::uint8_t v = FieldByte(res * std::hypot(dx, dy), options.field);
      if (v > 0) kernel_.push_back({dx, dy, v});
    }
  }
}

void Submap::SyncFieldBounds() {
  const grid::OccupancyGrid& g = *grid_;
  if (field_.width() == g.width() && field_.height() == g.height() && field_.origin() == g.origin()) return;
  LikelihoodField grown(g.origin(), g.resolution(), g.width(), g.height());
  if (!field_.empty()) {
    // Both origins are multiples of the resolution: the old field sits at an integer cell offset.
    const int ox = static_cast<int>(std::lround((field_.origin().x() - g.origin().x()) / g.resolution()));
    const int oy = static_cast<int>(std::lround((field_.origin().y() - g.origin().y()) / g.resolution()));
    for (int y = 0; y < field_.height(); ++y) {
      for (int x = 0; x < field_.width(); ++x) grown.MutableCell(x + ox, y + oy) = field_.Cell(x, y);
    }
  }
  field_ = std::move(grown);
}

void Submap::Stamp(const CellIndex& cell) {
  // Kernel values scaled in 1/256 steps (integer arithmetic in the inner loop).
  const int scale =
      options_.field_by_occupancy ? static_cast<int>(std::lround(256.0 * grid_->Probability(cell))) : 256;
  for (const KernelCell& k : kernel_) {
    const int x = cell.x + k.dx;
    const int y = cell.y + k.dy;
    if (x < 0 || y < 0 || x >= field_.width() || y >= field_.height()) continue;
    std::uint8_t& v = field_.MutableCell(x, y);
    v = std::max(v, static_cast<std::uint8_t>(std::min(255, (k.value * scale + 128) >> 8)));
  }
}

void Submap::Insert(const msg::LaserScan& scan, const Pose2& T_local_laser) {
  SEMNAV_CHECK(!finished_, "cannot insert into a finished submap");
  grid::InsertScan(scan, T_local_laser, options_.insertion, &*grid_);
  SyncFieldBounds();
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    if (!scan.IsHit(i) || scan.ranges[i] > options_.insertion.max_hit_range) continue;
    const double angle = T_local_laser.theta() + scan.BeamAngle(i);
    const Eigen::Vector2d end =
        T_local_laser.translation() + static_cast<double>(scan.ranges[i]) * Eigen::Vector2d(std::cos(angle), std::sin(angle));
    const CellIndex cell = grid_->WorldToCell(end);
    if (grid_->State(cell) == grid::CellState::kOccupied) Stamp(cell);
  }
  ++num_scans_;
}

void Submap::Finish() {
  if (finished_) return;
  finished_ = true;
  const grid::OccupancyGrid& g = *grid_;
  cv::Mat mask = grid::ObstacleMask(g);
  std::vector<cv::Point> occupied;
  if (!mask.empty()) cv::findNonZero(mask, occupied);
  if (occupied.empty()) {
    field_ = LikelihoodField();
    grid_.reset();
    return;
  }
  // Crop to the occupied cells plus the kernel radius: only there can the field be non-zero.
  const cv::Rect box = cv::boundingRect(occupied);
  const int margin = static_cast<int>(std::ceil(options_.field.max_distance / g.resolution())) + 1;
  const cv::Rect crop = (box + cv::Size(2 * margin, 2 * margin) - cv::Point(margin, margin)) & cv::Rect(0, 0, mask.cols, mask.rows);
  const cv::Mat distances = grid::EuclideanDistanceTransform(mask(crop).clone(), g.resolution());
  const Eigen::Vector2d origin = g.origin() + g.resolution() * Eigen::Vector2d(crop.x, crop.y);
  field_ = LikelihoodField::FromDistances(distances.ptr<float>(0), crop.width, crop.height, origin, g.resolution(),
                                          options_.field);
  grid_.reset();
}

const FieldPyramid& Submap::Pyramid(int levels) {
  if (!pyramid_ || pyramid_->levels() != levels) pyramid_ = std::make_unique<FieldPyramid>(field_, levels);
  return *pyramid_;
}

std::size_t Submap::MemoryBytes() const {
  std::size_t bytes = field_.MemoryBytes();
  if (pyramid_) bytes += pyramid_->MemoryBytes();
  if (grid_) bytes += static_cast<std::size_t>(grid_->width()) * grid_->height() * 9;
  return bytes;
}

}  // namespace semnav::slam::internal
