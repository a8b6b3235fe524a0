#include "semnav/slam/internal/tiled_map.h"

#include <algorithm>
#include <cmath>

namespace semnav::slam::internal {
namespace {

int FloorDiv(int a, int bits) { return a >> bits; }  // arithmetic shift = floor division by 2^bits
int Mod(int a) { return a & (TiledMap::kTileSize - 1); }

}  // namespace

TiledMap::TiledMap(const grid::OccupancyGridOptions& grid, const LikelihoodFieldOptions& field)
    : grid_(grid), field_options_(field) {
  auto kernel = std::make_shared<std::vector<KernelCell>>();
  const int radius = static_cast<int>(std::floor(field.max_distance / grid.resolution));
  for (int dy = -radius; dy <= radius; ++dy) {
    for (int dx = -radius; dx <= radius; ++dx) {
      const std::uint8_t v = FieldByte(grid.resolution * std::hypot(dx, dy), field);
      if (v > 0) kernel->push_back({dx, dy, v});
    }
  }
  kernel_ = std::move(kernel);
}

std::uint8_t TiledMap::Field(const CellIndex& c) const {
  const Tile* t = FindTile(FloorDiv(c.x, kTileBits), FloorDiv(c.y, kTileBits));
  return t == nullptr ? 0 : t->field[static_cast<std::size_t>(Mod(c.y) * kTileSize + Mod(c.x))];
}

double TiledMap::SumOverField(const std::vector<Eigen::Vector2d>& points, const Pose2& pose,
                              const std::array<double, 256>& table) const {
  // Same arithmetic as Pose2::operator*(Vector2d), so scores equal the per-point formulation exactly.
  const double c = std::cos(pose.theta()), s = std::sin(pose.theta());
  const double x = pose.x(), y = pose.y();
  int tx = 0, ty = 0;
  const Tile* tile = nullptr;
  bool cached = false;
  double sum = 0.0;
  for (const Eigen::Vector2d& p : points) {
    const CellIndex cell = WorldToCell(Eigen::Vector2d(x + c * p.x() - s * p.y(), y + s * p.x() + c * p.y()));
    const int cx = FloorDiv(cell.x, kTileBits), cy = FloorDiv(cell.y, kTileBits);
    if (!cached || cx != tx || cy != ty) {
      tile = FindTile(cx, cy);
      tx = cx, ty = cy;
      cached = true;
    }
    const std::uint8_t v =
        tile == nullptr ? 0 : tile->field[static_cast<std::size_t>(Mod(cell.y) * kTileSize + Mod(cell.x))];
    sum += table[v];
  }
  return sum;
}

std::shared_ptr<TiledMap::Tile>& TiledMap::Slot(int tx, int ty) {
  if (tx < tx0_ || ty < ty0_ || tx >= tx0_ + width_ || ty >= ty0_ + height_) {
    // Grow with a margin, so a map that expands tile by tile is re-laid out only now and then.
    constexpr int kMargin = 8;
    const bool empty = width_ == 0;
    const int x0 = empty ? tx - kMargin : std::min(tx0_, tx - kMargin);
    const int y0 = empty ? ty - kMargin : std::min(ty0_, ty - kMargin);
    const int x1 = empty ? tx + kMargin : std::max(tx0_ + width_ - 1, tx + kMargin);
    const int y1 = empty ? ty + kMargin : std::max(ty0_ + height_ - 1, ty + kMargin);
    const std::size_t grown_width = static_cast<std::size_t>(x1 - x0 + 1);
    std::vector<std::shared_ptr<Tile>> grown(grown_width * static_cast<std::size_t>(y1 - y0 + 1));
    for (int iy = 0; iy < height_; ++iy) {
      for (int ix = 0; ix < width_; ++ix) {
        grown[static_cast<std::size_t>(ty0_ + iy - y0) * grown_width + static_cast<std::size_t>(tx0_ + ix - x0)] =
            std::move(table_[TableIndex(ix, iy)]);
      }
    }
    table_ = std::move(grown);
    tx0_ = x0, ty0_ = y0, width_ = x1 - x0 + 1, height_ = y1 - y0 + 1;
    cached_slot_ = nullptr;  // the slots moved
  }
  return table_[TableIndex(tx - tx0_, ty - ty0_)];
}

std::shared_ptr<TiledMap::Tile>& TiledMap::Refill(int tx, int ty) {
  std::shared_ptr<Tile>& slot = Slot(tx, ty);
  cached_slot_ = &slot;
  cached_writable_ = slot && slot.use_count() == 1 ? slot.get() : nullptr;
  cached_tx_ = tx, cached_ty_ = ty;
  return slot;
}

TiledMap::Tile* TiledMap::Writable(std::shared_ptr<Tile>& slot) {
  if (!slot) {
    slot = std::make_shared<Tile>();
    ++num_tiles_;
  } else if (slot.use_count() > 1) {
    slot = std::make_shared<Tile>(*slot);  // copy-on-write
  }
  return slot.get();
}

void TiledMap::Stamp(const CellIndex& c) {
  for (const KernelCell& k : *kernel_) {
    const CellIndex cell{c.x + k.dx, c.y + k.dy};
    std::shared_ptr<Tile>& slot = CachedSlot(cell);
    const std::size_t i = static_cast<std::size_t>(Mod(cell.y) * kTileSize + Mod(cell.x));
    Tile* t = cached_writable_;
    if (t == nullptr) {
      if (slot && slot->field[i] >= k.value) continue;  // no change: leave a shared tile shared
      t = cached_writable_ = Writable(slot);
    }
    t->field[i] = std::max(t->field[i], k.value);
  }
}

// A write to a tile another map shares is skipped when it would not change the cell (a miss on a
// cell at min_log_odds, a hit on one at max_log_odds, both already known): free space crossed by many
// beams saturates after a few scans, and skipping keeps the tile shared instead of cloning it for an
// identical copy. A tile this map owns alone is written without the test (a branch per cell there
// cost more than the write).
inline void TiledMap::Update(const CellIndex& c, float delta) {
  std::shared_ptr<Tile>& slot = CachedSlot(c);
  const std::size_t i = static_cast<std::size_t>(Mod(c.y) * kTileSize + Mod(c.x));
  Tile* t = cached_writable_;
  if (t == nullptr) {
    if (slot && slot->known[i]) {
      const float v = slot->log_odds[i];
      if ((delta < 0.0f && v <= grid_.min_log_odds) || (delta > 0.0f && v >= grid_.max_log_odds)) return;
    }
    t = cached_writable_ = Writable(slot);
  }
  t->log_odds[i] = std::clamp(t->log_odds[i] + delta, grid_.min_log_odds, grid_.max_log_odds);
  t->known[i] = 1;
}

void TiledMap::InsertScan(const msg::LaserScan& scan, const Pose2& T_map_laser,
                          const grid::ScanInsertionOptions& options) {
  cached_slot_ = nullptr;  // tiles may have become shared (resampling) since the last scan
  cached_writable_ = nullptr;
  const Eigen::Vector2d sensor = T_map_laser.translation();
  const double occupied_log_odds = std::log(grid_.occupied_threshold / (1.0 - grid_.occupied_threshold));
  std::vector<std::pair<Eigen::Vector2d, bool>> beams;
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    if (const std::optional<grid::BeamEnd> beam = grid::BeamEndPoint(scan, i, T_map_laser, options)) {
      beams.emplace_back(beam->end, beam->hit);
    }
  }
  // Like GMapping, every beam updates the cells it crosses (no once-per-scan bookkeeping, which would
  // cost a lookup per cell per particle); a cell hit by this scan is never cleared by it. Hit cells are
  // marked in a dense scratch raster over their bounding box (a hash-set lookup per traversed cell was
  // most of the insertion's cost); the marks are removed again afterwards, so the raster stays zero.
  std::vector<CellIndex> hit_cells;
  CellIndex low{1 << 30, 1 << 30}, high{-(1 << 30), -(1 << 30)};
  for (const auto& [end, hit] : beams) {
    if (!hit) continue;
    const CellIndex c = WorldToCell(end);
    hit_cells.push_back(c);
    low = {std::min(low.x, c.x), std::min(low.y, c.y)};
    high = {std::max(high.x, c.x), std::max(high.y, c.y)};
  }
  const int width = hit_cells.empty() ? 0 : high.x - low.x + 1;
  const int height = hit_cells.empty() ? 0 : high.y - low.y + 1;
  thread_local std::vector<std::uint8_t> marks;
  if (marks.size() < static_cast<std::size_t>(width) * static_cast<std::size_t>(height)) {
    marks.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0);
  }
  const auto mark = [&](const CellIndex& c) -> std::uint8_t* {
    if (c.x < low.x || c.x > high.x || c.y < low.y || c.y > high.y) return nullptr;
    return &marks[static_cast<std::size_t>(c.y - low.y) * static_cast<std::size_t>(width) +
                  static_cast<std::size_t>(c.x - low.x)];
  };
  for (const CellIndex& c : hit_cells) {
    std::uint8_t* m = mark(c);
    if (*m) continue;  // several beams of this scan ended in the cell: one hit update
    *m = 1;
    // The field is a max over stamps, so stamping a cell that was already occupied (stamped when it
    // crossed the threshold) changes nothing: stamp only on the crossing.
    const std::size_t i = static_cast<std::size_t>(Mod(c.y) * kTileSize + Mod(c.x));
    const Tile* before = CachedSlot(c).get();
    const bool was_occupied = before != nullptr && before->known[i] && before->log_odds[i] >= occupied_log_odds;
    Update(c, grid_.hit_log_odds);
    if (!was_occupied && CachedSlot(c)->log_odds[i] >= occupied_log_odds) Stamp(c);
  }
  for (const auto& [end, hit] : beams) {
    grid::TraverseRay(sensor, end, Eigen::Vector2d::Zero(), grid_.resolution, [&](const CellIndex& c) {
      const std::uint8_t* m = mark(c);
      if (m == nullptr || *m == 0) Update(c, grid_.miss_log_odds);
    });
    if (!hit) Update(WorldToCell(end), grid_.miss_log_odds);
  }
  for (const CellIndex& c : hit_cells) *mark(c) = 0;
}

void TiledMap::CollectTiles(std::vector<const Tile*>* seen) const {
  for (const std::shared_ptr<Tile>& tile : table_) {
    if (tile) seen->push_back(tile.get());
  }
}

grid::OccupancyGrid TiledMap::ToGrid() const {
  grid::OccupancyGrid out(grid_);
  int min_tx = 1 << 30, min_ty = 1 << 30, max_tx = -(1 << 30), max_ty = -(1 << 30);
  for (int iy = 0; iy < height_; ++iy) {
    for (int ix = 0; ix < width_; ++ix) {
      if (!table_[TableIndex(ix, iy)]) continue;
      min_tx = std::min(min_tx, tx0_ + ix), max_tx = std::max(max_tx, tx0_ + ix);
      min_ty = std::min(min_ty, ty0_ + iy), max_ty = std::max(max_ty, ty0_ + iy);
    }
  }
  if (min_tx > max_tx) return out;
  const double r = grid_.resolution;
  out.EnsureContains(Eigen::Vector2d(min_tx * kTileSize * r, min_ty * kTileSize * r),
                     Eigen::Vector2d(((max_tx + 1) * kTileSize - 0.5) * r, ((max_ty + 1) * kTileSize - 0.5) * r));
  for (int ty = min_ty; ty <= max_ty; ++ty) {
    for (int tx = min_tx; tx <= max_tx; ++tx) {
      const Tile* tile = FindTile(tx, ty);
      if (tile == nullptr) continue;
      for (int i = 0; i < kTileSize * kTileSize; ++i) {
        if (!tile->known[static_cast<std::size_t>(i)]) continue;
        const Eigen::Vector2d centre(((tx << kTileBits) + (i % kTileSize) + 0.5) * r,
                                     ((ty << kTileBits) + (i / kTileSize) + 0.5) * r);
        out.SetLogOdds(out.WorldToCell(centre), tile->log_odds[static_cast<std::size_t>(i)]);
      }
    }
  }
  return out;
}

}  // namespace semnav::slam::internal
