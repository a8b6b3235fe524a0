#pragma once

// A particle's occupancy map for the RBPF (rbpf.h): log-odds cells in 32 x 32 tiles shared between
// particles copy-on-write. Copying a TiledMap copies the tile table (pointers), not the cells; the
// first write to a tile that another map still shares clones that tile. Each tile also holds a byte
// likelihood field (likelihood_field.h: 255 exp(-d^2 / 2 sigma^2) to the nearest occupied cell),
// stamped when a cell turns occupied, so a particle's scan likelihood needs no distance transform.

#include <array>
#include <cstdint>
#include <memory>
#include <unordered_map>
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
      : grid_(other.grid_), field_options_(other.field_options_), tiles_(other.tiles_), kernel_(other.kernel_) {}
  TiledMap& operator=(const TiledMap& other) {
    grid_ = other.grid_;
    field_options_ = other.field_options_;
    tiles_ = other.tiles_;
    kernel_ = other.kernel_;
    cached_tile_ = nullptr;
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

  std::size_t num_tiles() const { return tiles_.size(); }
  // Adds the addresses of this map's tiles to `seen` (for counting distinct live tiles).
  void CollectTiles(std::vector<const Tile*>* seen) const;
  // Copies the cells into a dense grid (the output map).
  grid::OccupancyGrid ToGrid() const;

 private:
  static std::int64_t Key(int tx, int ty) {
    return (static_cast<std::int64_t>(tx) << 32) ^ static_cast<std::uint32_t>(ty);
  }
  Tile* MutableTile(int tx, int ty);
  // Tile of a cell, made writable, through a one-entry cache (consecutive cells of a ray mostly share
  // a tile, and a tile made unique stays unique during one scan).
  Tile* CachedTile(const CellIndex& c);
  void Update(const CellIndex& c, float delta);
  void Stamp(const CellIndex& c);

  grid::OccupancyGridOptions grid_;
  LikelihoodFieldOptions field_options_;
  std::unordered_map<std::int64_t, std::shared_ptr<Tile>> tiles_;
  struct KernelCell {
    int dx, dy;
    std::uint8_t value;
  };
  std::shared_ptr<const std::vector<KernelCell>> kernel_;
  std::int64_t cached_key_ = 0;
  Tile* cached_tile_ = nullptr;
};

}  // namespace semnav::slam::internal
