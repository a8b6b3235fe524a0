#include "semnav/slam/internal/tiled_map.h"

#include <algorithm>
#include <cmath>
#include <unordered_set>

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
  // cost a hash lookup per cell per particle); a cell hit by this scan is never cleared by it.
  std::unordered_set<std::int64_t> hit_cells;
  for (const auto& [end, hit] : beams) {
    if (!hit) continue;
    const CellIndex c = WorldToCell(end);
    if (!hit_cells.insert(Key(c.x, c.y)).second) continue;
    Update(c, grid_.hit_log_odds);
    const Tile* t = CachedTile(c);
    if (t->log_odds[static_cast<std::size_t>(Mod(c.y) * kTileSize + Mod(c.x))] >= occupied_log_odds) Stamp(c);
  }
  for (const auto& [end, hit] : beams) {
    grid::TraverseRay(sensor, end, Eigen::Vector2d::Zero(), grid_.resolution, [&](const CellIndex& c) {
      if (hit_cells.count(Key(c.x, c.y)) == 0) Update(c, grid_.miss_log_odds);
    });
    if (!hit) Update(WorldToCell(end), grid_.miss_log_odds);
  }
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
      const Eigen::Vector2d centre(((tx << kTileBits) + (i % kTileSize) + 0.5) * r, ((ty << kTileBits) + (i / kTileSize) + 0.5) * r);
      out.SetLogOdds(out.WorldToCell(centre), tile->log_odds[static_cast<std::size_t>(i)]);
    }
  }
  return out;
}

}  // namespace semnav::slam::internal
