#include "semnav/grid/occupancy_grid.h"

#include <algorithm>
#include <cmath>

namespace semnav::grid {

Status OccupancyGridOptions::Validate() const {
  auto invalid = [](const char* field, const char* why) {
    return MakeError(ErrorCode::kInvalidArgument, why).WithField(field);
  };
  if (!(resolution > 0.0) || !std::isfinite(resolution)) return invalid("resolution", "must be > 0");
  if (!(hit_log_odds > 0.0f)) return invalid("hit_log_odds", "must be > 0");
  if (!(miss_log_odds < 0.0f)) return invalid("miss_log_odds", "must be < 0");
  if (!(min_log_odds < 0.0f) || !(max_log_odds > 0.0f)) {
    return invalid("min_log_odds/max_log_odds", "need min_log_odds < 0 < max_log_odds");
  }
  if (!(free_threshold >= 0.0 && free_threshold < occupied_threshold && occupied_threshold <= 1.0)) {
    return invalid("free_threshold/occupied_threshold", "need 0 <= free_threshold < occupied_threshold <= 1");
  }
  if (growth_margin_cells < 0) return invalid("growth_margin_cells", "must be >= 0");
  return Status::Ok();
}

OccupancyGrid::OccupancyGrid(const OccupancyGridOptions& options) : options_(options) {
  SEMNAV_CHECK(options_.Validate().ok(), options_.Validate().ok() ? "" : options_.Validate().error().ToString());
}

OccupancyGrid::OccupancyGrid(const OccupancyGridOptions& options, const Eigen::Vector2d& origin, int width, int height)
    : OccupancyGrid(options) {
  SEMNAV_CHECK(width >= 0 && height >= 0, "grid size must be non-negative");
  origin_ = origin;
  width_ = width;
  height_ = height;
  log_odds_.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0.0f);
  known_.assign(log_odds_.size(), 0);
  batch_stamp_.assign(log_odds_.size(), 0);
}

Result<OccupancyGrid> OccupancyGrid::FromMessage(const msg::OccupancyGrid& message,
                                                 const OccupancyGridOptions& options) {
  if (Status s = options.Validate(); !s.ok()) return s.error();
  if (std::abs(message.info.origin.yaw()) > 1e-9) {
    return MakeError(ErrorCode::kUnsupported, "rotated map origins are not supported by OccupancyGrid")
        .WithField("origin");
  }
  if (message.data.size() != static_cast<std::size_t>(message.info.width) * message.info.height) {
    return MakeError(ErrorCode::kInvalidArgument, "data size does not match width x height").WithField("data");
  }
  OccupancyGridOptions grid_options = options;
  grid_options.resolution = message.info.resolution;
  if (Status s = grid_options.Validate(); !s.ok()) return s.error();
  OccupancyGrid grid(grid_options, message.info.origin.translation().head<2>(), static_cast<int>(message.info.width),
                     static_cast<int>(message.info.height));
  for (int y = 0; y < grid.height_; ++y) {
    for (int x = 0; x < grid.width_; ++x) {
      const std::int8_t value = message.at(static_cast<std::uint32_t>(x), static_cast<std::uint32_t>(y));
      if (value < 0) continue;
      const double p = std::clamp(static_cast<double>(value) / 100.0, 1e-6, 1.0 - 1e-6);
      grid.SetLogOdds({x, y}, static_cast<float>(std::log(p / (1.0 - p))));
    }
  }
  return grid;
}

msg::OccupancyGrid OccupancyGrid::ToMessage() const {
  msg::OccupancyGrid message;
  message.header.frame_id = msg::kMapFrame;
  message.info.resolution = static_cast<float>(resolution());
  message.info.width = static_cast<std::uint32_t>(width_);
  message.info.height = static_cast<std::uint32_t>(height_);
  message.info.origin = Pose3::FromPose2(Pose2(origin_.x(), origin_.y(), 0.0));
  message.data.resize(log_odds_.size());
  for (int y = 0; y < height_; ++y) {
    for (int x = 0; x < width_; ++x) {
      const CellState state = State({x, y});
      message.data[Index({x, y})] = state == CellState::kOccupied ? msg::OccupancyGrid::kOccupied
                                    : state == CellState::kFree   ? msg::OccupancyGrid::kFree
                                                                  : msg::OccupancyGrid::kUnknown;
    }
  }
  return message;
}

double OccupancyGrid::Probability(const CellIndex& cell) const {
  return 1.0 - 1.0 / (1.0 + std::exp(static_cast<double>(LogOdds(cell))));
}

CellState OccupancyGrid::State(const CellIndex& cell) const {
  if (!IsKnown(cell)) return CellState::kUnknown;
  const double p = Probability(cell);
  if (p >= options_.occupied_threshold) return CellState::kOccupied;
  if (p <= options_.free_threshold) return CellState::kFree;
  return CellState::kUnknown;
}

void OccupancyGrid::Update(const CellIndex& cell, float delta) {
  SEMNAV_CHECK(Contains(cell), "update outside the grid");
  const std::size_t i = Index(cell);
  log_odds_[i] = std::clamp(log_odds_[i] + delta, options_.min_log_odds, options_.max_log_odds);
  known_[i] = 1;
}

bool OccupancyGrid::UpdateOncePerBatch(const CellIndex& cell, float delta) {
  SEMNAV_CHECK(Contains(cell), "update outside the grid");
  const std::size_t i = Index(cell);
  if (batch_stamp_[i] == batch_ && batch_ != 0) return false;
  batch_stamp_[i] = batch_;
  Update(cell, delta);
  return true;
}

void OccupancyGrid::SetLogOdds(const CellIndex& cell, float log_odds) {
  SEMNAV_CHECK(Contains(cell), "set outside the grid");
  const std::size_t i = Index(cell);
  log_odds_[i] = std::clamp(log_odds, options_.min_log_odds, options_.max_log_odds);
  known_[i] = 1;
}

OccupancyGrid::Counts OccupancyGrid::CountStates() const {
  Counts counts;
  for (int y = 0; y < height_; ++y) {
    for (int x = 0; x < width_; ++x) {
      switch (State({x, y})) {
        case CellState::kFree: ++counts.free; break;
        case CellState::kOccupied: ++counts.occupied; break;
        case CellState::kUnknown: ++counts.unknown; break;
      }
    }
  }
  return counts;
}

void OccupancyGrid::EnsureContains(const Eigen::Vector2d& min, const Eigen::Vector2d& max) {
  if (width_ == 0 || height_ == 0) {
    // First content: anchor the origin on a multiple of the resolution so maps of the same data
    // line up cell for cell.
    const double r = resolution();
    origin_ = Eigen::Vector2d(std::floor(min.x() / r), std::floor(min.y() / r)) * r;
  }
  const CellIndex lo = WorldToCell(min);
  const CellIndex hi = WorldToCell(max);
  if (Contains(lo) && Contains(hi)) return;
  const int margin = options_.growth_margin_cells;
  CellIndex new_min{0, 0};
  CellIndex new_max{width_ - 1, height_ - 1};
  if (width_ == 0 || height_ == 0) {
    new_min = lo;
    new_max = hi;
  } else {
    if (lo.x < 0) new_min.x = lo.x - margin;
    if (lo.y < 0) new_min.y = lo.y - margin;
    if (hi.x >= width_) new_max.x = hi.x + margin;
    if (hi.y >= height_) new_max.y = hi.y + margin;
  }
  Resize(new_min, new_max.x - new_min.x + 1, new_max.y - new_min.y + 1);
}

void OccupancyGrid::Resize(const CellIndex& new_min, int new_width, int new_height) {
  std::vector<float> log_odds(static_cast<std::size_t>(new_width) * static_cast<std::size_t>(new_height), 0.0f);
  std::vector<std::uint8_t> known(log_odds.size(), 0);
  std::vector<std::uint32_t> batch_stamp(log_odds.size(), 0);
  for (int y = 0; y < height_; ++y) {
    const std::size_t src = static_cast<std::size_t>(y) * static_cast<std::size_t>(width_);
    const std::size_t dst = static_cast<std::size_t>(y - new_min.y) * static_cast<std::size_t>(new_width) +
                            static_cast<std::size_t>(-new_min.x);
    std::copy_n(log_odds_.begin() + static_cast<std::ptrdiff_t>(src), width_,
                log_odds.begin() + static_cast<std::ptrdiff_t>(dst));
    std::copy_n(known_.begin() + static_cast<std::ptrdiff_t>(src), width_,
                known.begin() + static_cast<std::ptrdiff_t>(dst));
    std::copy_n(batch_stamp_.begin() + static_cast<std::ptrdiff_t>(src), width_,
                batch_stamp.begin() + static_cast<std::ptrdiff_t>(dst));
  }
  origin_ += resolution() * Eigen::Vector2d(new_min.x, new_min.y);
  width_ = new_width;
  height_ = new_height;
  log_odds_ = std::move(log_odds);
  known_ = std::move(known);
  batch_stamp_ = std::move(batch_stamp);
}

}  // namespace semnav::grid
