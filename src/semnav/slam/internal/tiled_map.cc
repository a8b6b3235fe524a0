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
  const auto it = tiles_.find(Key(FloorDiv(c.x, kTileBits), FloorDiv(c.y, kTileBits)));
  if (it == tiles_.end()) return 0;
  return it->second->field[static_cast<std::size_t>(Mod(c.y) * kTileSize + Mod(c.x))];
}

double TiledMap::SumOverField(const std::vector<Eigen::Vector2d>& points, const Pose2& pose,
                              const std::array<double, 256>& table) const {
  // Same arithmetic as Pose2::operator*(Vector2d), so scores equal the per-point formulation exactly.
  const double c = std::cos(pose.theta()), s = std::sin(pose.theta());
  const double x = pose.x(), y = pose.y();
  std::int64_t key = 0;
  const Tile* tile = nullptr;
  bool cached = false;
  double sum = 0.0;
  for (const Eigen::Vector2d& p : points) {
    const CellIndex cell = WorldToCell(Eigen::Vector2d(x + c * p.x() - s * p.y(), y + s * p.x() + c * p.y()));
    const std::int64_t k = Key(FloorDiv(cell.x, kTileBits), FloorDiv(cell.y, kTileBits));
    if (!cached || k != key) {
      const auto it = tiles_.find(k);
      tile = it == tiles_.end() ? nullptr : it->second.get();
      key = k;
      cached = true;
    }
    const std::uint8_t v =
        tile == nullptr ? 0 : tile->field[static_cast<std::size_t>(Mod(cell.y) * kTileSize + Mod(cell.x))];
    sum += table[v];
  }
  return sum;
}

TiledMap::Tile* TiledMap::MutableTile(int tx, int ty) {
  std::shared_ptr<Tile>& slot = tiles_[Key(tx, ty)];
  if (!slot) {
    slot = std::make_shared<Tile>();
  } else if (slot.use_count() > 1) {
    slot = std::make_shared<Tile>(*slot);  // copy-on-write
  }
  return slot.get();
}

TiledMap::Tile* TiledMap::CachedTile(const CellIndex& c) {
  const std::int64_t key = Key(FloorDiv(c.x, kTileBits), FloorDiv(c.y, kTileBits));
  if (cached_tile_ == nullptr || key != cached_key_) {
    cached_tile_ = MutableTile(FloorDiv(c.x, kTileBits), FloorDiv(c.y, kTileBits));
    cached_key_ = key;
  }
  return cached_tile_;
}

void TiledMap::Stamp(const CellIndex& c) {
  for (const KernelCell& k : *kernel_) {
    const CellIndex cell{c.x + k.dx, c.y + k.dy};
    std::uint8_t& v = CachedTile(cell)->field[static_cast<std::size_t>(Mod(cell.y) * kTileSize + Mod(cell.x))];
    v = std::max(v, k.value);
  }
}

void TiledMap::Update(const CellIndex& c, float delta) {
  Tile* t = CachedTile(c);
  const std::size_t i = static_cast<std::size_t>(Mod(c.y) * kTileSize + Mod(c.x));
  t->log_odds[i] = std::clamp(t->log_odds[i] + delta, grid_.min_log_odds, grid_.max_log_odds);
  t->known[i] = 1;
}

void TiledMap::InsertScan(const msg::LaserScan& scan, const Pose2& T_map_laser,
                          const grid::ScanInsertionOptions& options) {
  cached_tile_ = nullptr;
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
    Update(c, grid_.hit_log_odds);
    const Tile* t = CachedTile(c);
    if (t->log_odds[static_cast<std::size_t>(Mod(c.y) * kTileSize + Mod(c.x))] >= occupied_log_odds) Stamp(c);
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
  for (const auto& [key, tile] : tiles_) seen->push_back(tile.get());
}

grid::OccupancyGrid TiledMap::ToGrid() const {
  grid::OccupancyGrid out(grid_);
  if (tiles_.empty()) return out;
  int min_tx = 1 << 30, min_ty = 1 << 30, max_tx = -(1 << 30), max_ty = -(1 << 30);
  for (const auto& [key, tile] : tiles_) {
    const int tx = static_cast<int>(key >> 32);
    const int ty = static_cast<int>(static_cast<std::int32_t>(key & 0xffffffff));
    min_tx = std::min(min_tx, tx), max_tx = std::max(max_tx, tx);
    min_ty = std::min(min_ty, ty), max_ty = std::max(max_ty, ty);
  }
  const double r = grid_.resolution;
  out.EnsureContains(Eigen::Vector2d(min_tx * kTileSize * r, min_ty * kTileSize * r),
                     Eigen::Vector2d(((max_tx + 1) * kTileSize - 0.5) * r, ((max_ty + 1) * kTileSize - 0.5) * r));
  for (const auto& [key, tile] : tiles_) {
    const int tx = static_cast<int>(key >> 32);
    const int ty = static_cast<int>(static_cast<std::int32_t>(key & 0xffffffff));
    for (int i = 0; i < kTileSize * kTileSize; ++i) {
      if (!tile->known[static_cast<std::size_t>(i)]) continue;
      const Eigen::Vector2d centre(((tx << kTileBits) + (i % kTileSize) + 0.5) * r,
                                   ((ty << kTileBits) + (i / kTileSize) + 0.5) * r);
      out.SetLogOdds(out.WorldToCell(centre), tile->log_odds[static_cast<std::size_t>(i)]);
    }
  }
  return out;
}

}  // namespace semnav::slam::internal
