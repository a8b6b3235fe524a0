#pragma once

// A particle's occupancy map for the RBPF (rbpf.h): log-odds cells in 32 x 32 tiles shared between
// particles copy-on-write. Copying a TiledMap copies the tile table (pointers), not the cells; the
// first write to a tile that another map still shares clones that tile. Each tile also holds a byte
// likelihood field (likelihood_field.h: 255 exp(-d^2 / 2 sigma^2) to the nearest occupied cell),
// stamped when a cell turns occupied, so a particle's scan likelihood needs no distance transform.

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "semnav/core/grid_index.h"
#include "semnav/core/pose2.h"
#include "semnav/grid/occupancy_grid.h"
#include "semnav/grid/scan_insertion.h"
#include "semnav/messages/laser_scan.h"
#include "semnav/slam/likelihood_field.h"

namespace semnav::slam::internal {

class TiledMap {
 public:
  static constexpr int kTileBits = 5;
  static constexpr int kTileSize = 1 << kTileBits;
  struct Tile {
    std::array<float, kTileSize * kTileSize> log_odds{};
    std::array<std::uint8_t, kTileSize * kTileSize> field{};
    std::array<std::uint8_t, kTileSize * kTileSize> known{};
  };

  TiledMap(const grid::OccupancyGridOptions& grid, const LikelihoodFieldOptions& field);
  TiledMap(const TiledMap& other)
      : grid_(other.grid_),
        field_options_(other.field_options_),
        table_(other.table_),
        tx0_(other.tx0_),
        ty0_(other.ty0_),
        width_(other.width_),
        height_(other.height_),
        num_tiles_(other.num_tiles_),
        kernel_(other.kernel_) {}
  TiledMap& operator=(const TiledMap& other) {
    grid_ = other.grid_;
    field_options_ = other.field_options_;
    table_ = other.table_;
    tx0_ = other.tx0_, ty0_ = other.ty0_, width_ = other.width_, height_ = other.height_;
    num_tiles_ = other.num_tiles_;
    kernel_ = other.kernel_;
    cached_slot_ = nullptr;
    cached_writable_ = nullptr;
    return *this;
  }

  double resolution() const { return grid_.resolution; }
  CellIndex WorldToCell(const Eigen::Vector2d& p) const {
    return CellIndexFromWorld(p, Eigen::Vector2d::Zero(), grid_.resolution);
  }
  // Field byte of a cell (0 where no tile exists).
  std::uint8_t Field(const CellIndex& c) const;
  // Sum of table[Field(cell of pose * p)] over `points`: a particle's scan log-likelihood with the log
  // of each field byte precomputed. The filter's hot loop (every candidate pose of every particle), so
  // the rotation is computed once per pose and the tile looked up once per run of points that share
  // it (consecutive beams mostly do): perf on aces had sincos, log and the tile hash at 36 % of the
  // time when this went through Pose2 * p, std::log and Field() per point.
  double SumOverField(const std::vector<Eigen::Vector2d>& points, const Pose2& pose,
                      const std::array<double, 256>& table) const;

  // Ray-casts a scan (seed 000 eq. 5; each cell once per scan, hits win) and stamps the field.
  void InsertScan(const msg::LaserScan& scan, const Pose2& T_map_laser, const grid::ScanInsertionOptions& options);

  std::size_t num_tiles() const { return num_tiles_; }
  // Adds the addresses of this map's tiles to `seen` (for counting distinct live tiles).
  void CollectTiles(std::vector<const Tile*>* seen) const;
  // Copies the cells into a dense grid (the output map).
  grid::OccupancyGrid ToGrid() const;

 private:
  // The tile of tile coordinates (tx, ty), nullptr where none exists.
  const Tile* FindTile(int tx, int ty) const {
    const unsigned ix = static_cast<unsigned>(tx - tx0_), iy = static_cast<unsigned>(ty - ty0_);
    if (ix >= static_cast<unsigned>(width_) || iy >= static_cast<unsigned>(height_)) return nullptr;
    return table_[TableIndex(static_cast<int>(ix), static_cast<int>(iy))].get();
  }
  // Index into table_ of the tile (tx0_ + ix, ty0_ + iy).
  std::size_t TableIndex(int ix, int iy) const {
    return static_cast<std::size_t>(iy) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(ix);
  }
  // The table slot of (tx, ty), growing the table to contain it (the slot may hold no tile yet).
  std::shared_ptr<Tile>& Slot(int tx, int ty);
  // Slot of a cell's tile through a one-entry cache (consecutive cells of a ray mostly share a tile).
  std::shared_ptr<Tile>& CachedSlot(const CellIndex& c) {
    const int tx = c.x >> kTileBits, ty = c.y >> kTileBits;  // arithmetic shift = floor division
    if (cached_slot_ != nullptr && tx == cached_tx_ && ty == cached_ty_) [[likely]] {
      return *cached_slot_;
    }
    return Refill(tx, ty);
  }
  // Points the cache at (tx, ty); out of line, so that the hit path above inlines into the ray loop.
  [[gnu::noinline]] std::shared_ptr<Tile>& Refill(int tx, int ty);
  // The slot's tile made writable: created if absent, cloned if another map shares it (copy-on-write).
  Tile* Writable(std::shared_ptr<Tile>& slot);
  // Inlined into the ray loop of InsertScan (a call per traversed cell was a quarter of the filter's time).
  [[gnu::always_inline]] inline void Update(const CellIndex& c, float delta);
  void Stamp(const CellIndex& c);

  grid::OccupancyGridOptions grid_;
  LikelihoodFieldOptions field_options_;
  // Dense table of tile pointers over the tiles' bounding box (tx0_, ty0_, width_ x height_): a lookup
  // is index arithmetic, where the hash map it replaced cost a hash and a probe per lookup (perf on
  // aces: 9 % of the filter's time in the hash map's find and operator[]). A map spans a few thousand
  // tiles at most, so copying the table at resampling stays cheap.
  std::vector<std::shared_ptr<Tile>> table_;
  int tx0_ = 0, ty0_ = 0, width_ = 0, height_ = 0;
  std::size_t num_tiles_ = 0;
  struct KernelCell {
    int dx, dy;
    std::uint8_t value;
  };
  std::shared_ptr<const std::vector<KernelCell>> kernel_;
  int cached_tx_ = 0, cached_ty_ = 0;
  std::shared_ptr<Tile>* cached_slot_ = nullptr;
  Tile* cached_writable_ = nullptr;  // the cached slot's tile when this map owns it alone
};

}  // namespace semnav::slam::internal
