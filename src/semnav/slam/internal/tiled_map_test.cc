#include "semnav/slam/internal/tiled_map.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace semnav::slam::internal {
namespace {

grid::OccupancyGridOptions GridOptions() {
  grid::OccupancyGridOptions options;
  options.resolution = 0.05;
  return options;
}

// Three beams from the origin along +x with 0 rad increments: two end on walls at 1.0 and 2.0 m,
// the third (no return) clears up to the insertion's clearing distance.
msg::LaserScan ThreeBeamsAlongX(float third_range) {
  msg::LaserScan scan;
  scan.angle_min = 0.0f;
  scan.angle_increment = 0.0f;
  scan.range_min = 0.1f;
  scan.range_max = 10.0f;
  scan.ranges = {1.02f, 2.02f, third_range};
  return scan;
}

float CellLogOdds(const TiledMap& map, double x, double y) {
  const grid::OccupancyGrid g = map.ToGrid();
  return g.LogOdds(g.WorldToCell(Eigen::Vector2d(x, y)));
}

TEST(TiledMap, HitsWinOverMissesOfTheSameScanAndEveryBeamClearsTheCellsItCrosses) {
  const grid::OccupancyGridOptions options = GridOptions();
  TiledMap map(options, LikelihoodFieldOptions{0.05, 0.15});
  grid::ScanInsertionOptions insertion;
  insertion.no_return_clear_distance = 3.0;
  map.InsertScan(ThreeBeamsAlongX(20.0f), Pose2(0.0, 0.0, 0.0), insertion);
  // The 1 m wall cell: hit once, although the 2 m beam and the no-return beam pass through it.
  EXPECT_FLOAT_EQ(CellLogOdds(map, 1.025, 0.025), options.hit_log_odds);
  // The 2 m wall cell: hit once; only the no-return beam (cleared to 3 m) crosses it.
  EXPECT_FLOAT_EQ(CellLogOdds(map, 2.025, 0.025), options.hit_log_odds);
  // Between the walls two beams (2 m and no-return) cross: two miss updates, GMapping's rule.
  EXPECT_FLOAT_EQ(CellLogOdds(map, 1.525, 0.025), 2.0f * options.miss_log_odds);
  // In front of the first wall all three beams cross.
  EXPECT_FLOAT_EQ(CellLogOdds(map, 0.525, 0.025), 3.0f * options.miss_log_odds);
  // Beyond the second wall only the no-return beam, whose last cell is cleared too.
  EXPECT_FLOAT_EQ(CellLogOdds(map, 2.525, 0.025), options.miss_log_odds);
  EXPECT_FLOAT_EQ(CellLogOdds(map, 2.975, 0.025), options.miss_log_odds);
  EXPECT_FLOAT_EQ(CellLogOdds(map, 3.075, 0.025), 0.0f);
}

TEST(TiledMap, ScratchMarksDoNotLeakIntoTheNextScan) {
  // A second scan whose beam crosses the cell the first scan hit must clear it: the hit marks of the
  // first insertion are gone.
  const grid::OccupancyGridOptions options = GridOptions();
  TiledMap map(options, LikelihoodFieldOptions{0.05, 0.15});
  grid::ScanInsertionOptions insertion;
  insertion.no_return_clear_distance = 0.0;
  msg::LaserScan near = ThreeBeamsAlongX(1.02f);
  near.ranges = {1.02f};
  map.InsertScan(near, Pose2(0.0, 0.0, 0.0), insertion);
  msg::LaserScan far = near;
  far.ranges = {2.02f};
  map.InsertScan(far, Pose2(0.0, 0.0, 0.0), insertion);
  EXPECT_FLOAT_EQ(CellLogOdds(map, 1.025, 0.025), options.hit_log_odds + options.miss_log_odds);
  EXPECT_FLOAT_EQ(CellLogOdds(map, 2.025, 0.025), options.hit_log_odds);
}

// 357 beams almost all around, ranges drawn uniformly in [0.5, 6] m.
msg::LaserScan RandomScan(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> range(0.5f, 6.0f);
  msg::LaserScan scan;
  scan.angle_min = -3.1f;
  scan.angle_increment = 0.0174f;
  scan.range_min = 0.1f;
  scan.range_max = 20.0f;
  for (int i = 0; i < 357; ++i) scan.ranges.push_back(range(rng));
  return scan;
}

TEST(TiledMap, SumOverFieldEqualsThePerPointSum) {
  const grid::OccupancyGridOptions options = GridOptions();
  TiledMap map(options, LikelihoodFieldOptions{0.05, 0.15});
  grid::ScanInsertionOptions insertion;
  const msg::LaserScan scan = RandomScan(7);
  for (int k = 0; k < 3; ++k) map.InsertScan(scan, Pose2(0.0, 0.0, 0.0), insertion);
  std::array<double, 256> table{};
  for (int v = 0; v < 256; ++v) table[static_cast<std::size_t>(v)] = std::log(std::max(v, 1) / 255.0);
  std::vector<Eigen::Vector2d> points;
  for (std::size_t i = 0; i < scan.ranges.size(); i += 2) {
    const double a = scan.BeamAngle(i);
    points.emplace_back(scan.ranges[i] * std::cos(a), scan.ranges[i] * std::sin(a));
  }
  points.emplace_back(80.0, -80.0);  // far outside every tile: field byte 0
  int points_on_walls = 0;
  for (const Pose2& pose : {Pose2(0.0, 0.0, 0.0), Pose2(0.03, -0.02, 0.01), Pose2(-1.3, 2.2, 2.5)}) {
    double expected = 0.0;
    for (const Eigen::Vector2d& p : points) {
      const std::uint8_t v = map.Field(map.WorldToCell(pose * p));
      points_on_walls += v == 255 ? 1 : 0;
      expected += table[v];
    }
    EXPECT_DOUBLE_EQ(map.SumOverField(points, pose, table), expected);
  }
  EXPECT_GT(points_on_walls, 150);  // the identity pose puts every endpoint on its own wall cell
}

std::size_t DistinctTiles(const std::vector<const TiledMap*>& maps) {
  std::vector<const TiledMap::Tile*> tiles;
  for (const TiledMap* m : maps) m->CollectTiles(&tiles);
  std::sort(tiles.begin(), tiles.end());
  return static_cast<std::size_t>(std::unique(tiles.begin(), tiles.end()) - tiles.begin());
}

TEST(TiledMap, CopiesShareTilesUntilAWriteChangesACell) {
  const grid::OccupancyGridOptions options = GridOptions();
  TiledMap original(options, LikelihoodFieldOptions{0.05, 0.15});
  grid::ScanInsertionOptions insertion;
  const msg::LaserScan scan = RandomScan(3);
  // Ten identical scans saturate every cell they touch (misses at min_log_odds after five, hits at
  // max_log_odds after five).
  for (int k = 0; k < 10; ++k) original.InsertScan(scan, Pose2(0.0, 0.0, 0.0), insertion);
  const grid::OccupancyGrid before = original.ToGrid();
  const std::size_t tiles = original.num_tiles();
  ASSERT_GT(tiles, 4u);

  TiledMap copy = original;
  EXPECT_EQ(DistinctTiles({&original, &copy}), tiles);
  // The same scan again changes no cell: the copy still shares every tile.
  copy.InsertScan(scan, Pose2(0.0, 0.0, 0.0), insertion);
  EXPECT_EQ(DistinctTiles({&original, &copy}), tiles);
  // A scan from elsewhere changes cells: the copy clones the tiles it writes, the original is untouched.
  copy.InsertScan(scan, Pose2(0.7, -0.4, 0.3), insertion);
  EXPECT_GT(DistinctTiles({&original, &copy}), tiles);
  EXPECT_EQ(original.num_tiles(), tiles);
  const grid::OccupancyGrid after = original.ToGrid();
  ASSERT_EQ(after.width(), before.width());
  ASSERT_EQ(after.height(), before.height());
  int changed_in_copy = 0;
  const grid::OccupancyGrid copied = copy.ToGrid();
  for (int y = 0; y < before.height(); ++y) {
    for (int x = 0; x < before.width(); ++x) {
      const CellIndex c{x, y};
      ASSERT_EQ(after.LogOdds(c), before.LogOdds(c));
      const Eigen::Vector2d w = before.CellCenter(c);
      changed_in_copy += copied.LogOdds(copied.WorldToCell(w)) != before.LogOdds(c) ? 1 : 0;
    }
  }
  EXPECT_GT(changed_in_copy, 100);
}

}  // namespace
}  // namespace semnav::slam::internal
