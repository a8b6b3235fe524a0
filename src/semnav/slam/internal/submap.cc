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
  field_margin_ = radius + 1;
  for (int dy = -radius; dy <= radius; ++dy) {
    for (int dx = -radius; dx <= radius; ++dx) {
      const std::uint8_t v = FieldByte(res * std::hypot(dx, dy), options.field);
      if (v > 0) kernel_.push_back({dx, dy, v});
    }
  }
  const double max_cells = options.field.max_distance / res;
  const int entries = static_cast<int>(std::ceil(max_cells * max_cells * kSquaredSteps)) + 1;
  by_squared_distance_.resize(static_cast<std::size_t>(entries) + 1);
  for (int i = 0; i <= entries; ++i) {
    by_squared_distance_[static_cast<std::size_t>(i)] =
        FieldByte(res * std::sqrt(static_cast<double>(i) / kSquaredSteps), options.field);
  }
}

std::uint64_t Submap::HitKey(const CellIndex& cell) const {
  // The grid's origin is a multiple of the resolution and moves when it grows: key by the cell's
  // index in a world-aligned frame so the sums survive growth.
  const double res = grid_->resolution();
  const auto gx = static_cast<std::int64_t>(cell.x + std::lround(grid_->origin().x() / res));
  const auto gy = static_cast<std::int64_t>(cell.y + std::lround(grid_->origin().y() / res));
  return (static_cast<std::uint64_t>(gx + (std::int64_t{1} << 31)) << 32) |
         static_cast<std::uint64_t>(gy + (std::int64_t{1} << 31));
}

Eigen::Vector2d Submap::KernelCentre(const CellIndex& cell) const {
  const auto it = hits_.find(HitKey(cell));
  if (it == hits_.end() || it->second.n == 0) return grid_->CellCenter(cell);
  return Eigen::Vector2d(it->second.x, it->second.y) / it->second.n;
}

void Submap::StampAt(const Eigen::Vector2d& centre, int scale) {
  // Continuous field index with cell centres at integers (as LikelihoodField::Evaluate).
  const double res = field_.resolution();
  const double mu = (centre.x() - field_.origin().x()) / res - 0.5;
  const double mv = (centre.y() - field_.origin().y()) / res - 0.5;
  const double radius = options_.field.max_distance / res;
  const int x0 = std::max(0, static_cast<int>(std::ceil(mu - radius)));
  const int x1 = std::min(field_.width() - 1, static_cast<int>(std::floor(mu + radius)));
  const int y0 = std::max(0, static_cast<int>(std::ceil(mv - radius)));
  const int y1 = std::min(field_.height() - 1, static_cast<int>(std::floor(mv + radius)));
  const auto last = static_cast<long>(by_squared_distance_.size()) - 1;
  for (int y = y0; y <= y1; ++y) {
    const double dy2 = (y - mv) * (y - mv);
    for (int x = x0; x <= x1; ++x) {
      const long i = std::lround(((x - mu) * (x - mu) + dy2) * kSquaredSteps);
      if (i > last) continue;
      const int k = by_squared_distance_[static_cast<std::size_t>(i)];
      std::uint8_t& v = field_.MutableCell(x, y);
      v = std::max(v, static_cast<std::uint8_t>(std::min(255, (k * scale + 128) >> 8)));
    }
  }
}

void Submap::SyncFieldBounds() {
  // The field extends the grid by the kernel radius on every side: a wall at the edge of the grid
  // (the far end of the scans so far) gets its whole kernel.
  const grid::OccupancyGrid& g = *grid_;
  const Eigen::Vector2d origin = g.origin() - g.resolution() * Eigen::Vector2d::Constant(field_margin_);
  const int width = g.width() + 2 * field_margin_;
  const int height = g.height() + 2 * field_margin_;
  if (field_.width() == width && field_.height() == height && field_.origin() == origin) return;
  LikelihoodField grown(origin, g.resolution(), width, height);
  if (!field_.empty()) {
    // Both origins are multiples of the resolution: the old field sits at an integer cell offset.
    const int ox = static_cast<int>(std::lround((field_.origin().x() - origin.x()) / g.resolution()));
    const int oy = static_cast<int>(std::lround((field_.origin().y() - origin.y()) / g.resolution()));
    for (int y = 0; y < field_.height(); ++y) {
      std::copy_n(field_.values().data() + static_cast<std::size_t>(y) * field_.width(), field_.width(),
                  &grown.MutableCell(ox, y + oy));
    }
  }
  field_ = std::move(grown);
}

void Submap::Stamp(const CellIndex& cell) {
  // Kernel values scaled in 1/256 steps (integer arithmetic in the inner loop).
  const int scale =
      options_.field_by_occupancy ? static_cast<int>(std::lround(256.0 * grid_->Probability(cell))) : 256;
  if (options_.sub_cell_field) {
    StampAt(KernelCentre(cell), scale);
    return;
  }
  for (const KernelCell& k : kernel_) {
    const int x = cell.x + field_margin_ + k.dx;
    const int y = cell.y + field_margin_ + k.dy;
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
    if (options_.sub_cell_field) {
      HitSum& sum = hits_[HitKey(cell)];
      sum.x += end.x();
      sum.y += end.y();
      ++sum.n;
    }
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
  if (options_.sub_cell_field) {
    FinishSubCell(occupied);
    return;
  }
  // Crop to the occupied cells plus the kernel radius: only there can the field be non-zero (the
  // mask is padded by that radius, so the crop may reach beyond the grid).
  const cv::Rect box = cv::boundingRect(occupied);
  const int margin = field_margin_;
  cv::Mat padded;
  cv::copyMakeBorder(mask, padded, margin, margin, margin, margin, cv::BORDER_CONSTANT, cv::Scalar(0));
  const cv::Rect crop(box.x, box.y, box.width + 2 * margin, box.height + 2 * margin);  // in padded cells
  const cv::Mat distances = grid::EuclideanDistanceTransform(padded(crop).clone(), g.resolution());
  const Eigen::Vector2d origin = g.origin() + g.resolution() * Eigen::Vector2d(crop.x - margin, crop.y - margin);
  field_ = LikelihoodField::FromDistances(distances.ptr<float>(0), crop.width, crop.height, origin, g.resolution(),
                                          options_.field);
  grid_.reset();
}

void Submap::FinishSubCell(const std::vector<cv::Point>& occupied) {
  // The exact field of the final occupancy with each occupied cell at its mean hit: the maximum of
  // the unweighted kernels is exp(-d^2 / 2 sigma^2) of the distance d to the nearest mean hit.
  const grid::OccupancyGrid& g = *grid_;
  const cv::Rect box = cv::boundingRect(occupied);
  const int margin = field_margin_;
  const cv::Rect crop(box.x - margin, box.y - margin, box.width + 2 * margin, box.height + 2 * margin);
  std::vector<Eigen::Vector2d> centres;
  centres.reserve(occupied.size());
  for (const cv::Point& p : occupied) centres.push_back(KernelCentre(CellIndex{p.x, p.y}));
  field_ = LikelihoodField(g.origin() + g.resolution() * Eigen::Vector2d(crop.x, crop.y), g.resolution(), crop.width,
                           crop.height);
  for (const Eigen::Vector2d& c : centres) StampAt(c, 256);
  grid_.reset();
  hits_ = {};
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
