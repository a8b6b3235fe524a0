// GraphSlam's output map (graph_slam.h): the node scans ray-cast at their optimised poses.

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "semnav/grid/scan_insertion.h"
#include "semnav/slam/graph_slam.h"
#include "semnav/slam/internal/graph_slam_impl.h"

namespace semnav::slam {
namespace {

// Inclusive cell range [x0, x1] x [y0, y1] in the frame of a grid whose cell (0, 0) is at `origin`.
struct CellBox {
  int x0 = std::numeric_limits<int>::max();
  int y0 = std::numeric_limits<int>::max();
  int x1 = std::numeric_limits<int>::min();
  int y1 = std::numeric_limits<int>::min();
  bool empty() const { return x0 > x1; }
  bool Intersects(const CellBox& o) const { return !(o.x0 > x1 || o.x1 < x0 || o.y0 > y1 || o.y1 < y0); }
};

// World-frame box of what grid::InsertScan touches for `scan` at `pose`: the sensor and each beam's
// end (the same validity, no-return and clearing rules as InsertScan); false if it touches nothing.
bool ScanFootprint(const msg::LaserScan& scan, const Pose2& pose, const grid::ScanInsertionOptions& options,
                   Eigen::Vector2d* lo, Eigen::Vector2d* hi) {
  const Eigen::Vector2d sensor = pose.translation();
  *lo = *hi = sensor;
  bool any = false;
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    const std::optional<grid::BeamEnd> beam = grid::BeamEndPoint(scan, i, pose, options);
    if (!beam) continue;
    const Eigen::Vector2d& end = beam->end;
    *lo = lo->cwiseMin(end);
    *hi = hi->cwiseMax(end);
    any = true;
  }
  return any;
}

// Where the output map sits: cell-aligned (multiples of the resolution, one spare cell each side so
// floating-point rounding of a footprint corner cannot fall outside), and each node's cell box.
struct MapLayout {
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();
  int width = 0;
  int height = 0;
  std::vector<CellBox> footprints;  // per node; empty box: the scan touches nothing
};

struct PlacedScan {
  const msg::LaserScan* scan;
  Pose2 pose;
};

MapLayout Layout(const std::vector<PlacedScan>& scans, const grid::ScanInsertionOptions& insertion, double res) {
  MapLayout layout;
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> boxes(scans.size());
  std::vector<bool> touches(scans.size(), false);
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d hi = -lo;
  for (std::size_t i = 0; i < scans.size(); ++i) {
    touches[i] = ScanFootprint(*scans[i].scan, scans[i].pose, insertion, &boxes[i].first, &boxes[i].second);
    if (!touches[i]) continue;
    lo = lo.cwiseMin(boxes[i].first);
    hi = hi.cwiseMax(boxes[i].second);
  }
  layout.footprints.resize(scans.size());
  if (!(lo.x() <= hi.x())) return layout;
  const Eigen::Vector2d first = (lo / res).array().floor() - 1.0;
  const Eigen::Vector2d last = (hi / res).array().floor() + 1.0;
  layout.origin = first * res;
  layout.width = static_cast<int>(last.x() - first.x()) + 1;
  layout.height = static_cast<int>(last.y() - first.y()) + 1;
  for (std::size_t i = 0; i < scans.size(); ++i) {
    if (!touches[i]) continue;
    // One cell of slack: a footprint corner on a cell border may round either way in InsertScan.
    const Eigen::Vector2d a = ((boxes[i].first - layout.origin) / res).array().floor() - 1.0;
    const Eigen::Vector2d b = ((boxes[i].second - layout.origin) / res).array().floor() + 1.0;
    layout.footprints[i] = {static_cast<int>(a.x()), static_cast<int>(a.y()), static_cast<int>(b.x()),
                            static_cast<int>(b.y())};
  }
  return layout;
}

}  // namespace

grid::OccupancyGrid GraphSlam::BuildMap() const {
  const Impl& m = *impl_;
  grid::OccupancyGridOptions map_options = m.options.map;
  map_options.resolution = m.options.resolution;
  grid::ScanInsertionOptions insertion = m.options.insertion;
  insertion.max_hit_range = m.options.max_range;
  // Sized once: growing scan by scan copies the whole grid at each growth (twice the memory at the peak).
  std::vector<PlacedScan> placed;
  for (const Impl::Node& node : m.nodes) placed.push_back({&node.scan, m.graph.pose(node.vertex)});
  const MapLayout layout = Layout(placed, insertion, map_options.resolution);
  grid::OccupancyGrid map(map_options, layout.origin, layout.width, layout.height);
  for (const PlacedScan& p : placed) grid::InsertScan(*p.scan, p.pose, insertion, &map);
  return map;
}

msg::OccupancyGrid GraphSlam::BuildMapMessage(int tile_cells) const {
  SEMNAV_CHECK(tile_cells > 0, "tile size must be positive");
  const Impl& m = *impl_;
  grid::OccupancyGridOptions map_options = m.options.map;
  map_options.resolution = m.options.resolution;
  grid::ScanInsertionOptions insertion = m.options.insertion;
  insertion.max_hit_range = m.options.max_range;
  insertion.grow_grid = false;  // each tile keeps its bounds; the rays are clipped to it
  const double res = map_options.resolution;
  std::vector<PlacedScan> placed;
  for (const Impl::Node& node : m.nodes) placed.push_back({&node.scan, m.graph.pose(node.vertex)});
  const MapLayout layout = Layout(placed, insertion, res);
  msg::OccupancyGrid message;  // as OccupancyGrid::ToMessage() fills it
  message.header.frame_id = msg::kMapFrame;
  message.info.resolution = static_cast<float>(res);
  message.info.origin = Pose3::FromPose2(Pose2(layout.origin.x(), layout.origin.y(), 0.0));
  message.info.width = static_cast<std::uint32_t>(layout.width);
  message.info.height = static_cast<std::uint32_t>(layout.height);
  message.data.assign(static_cast<std::size_t>(layout.width) * static_cast<std::size_t>(layout.height),
                      msg::OccupancyGrid::kUnknown);
  // Every cell gets the updates (same order, same per-scan batching) it gets in BuildMap(), up to
  // floating-point rounding exactly on a cell border (the tile origins are sums of cell sizes).
  for (int ty = 0; ty < layout.height; ty += tile_cells) {
    for (int tx = 0; tx < layout.width; tx += tile_cells) {
      const CellBox box{tx, ty, std::min(tx + tile_cells, layout.width) - 1, std::min(ty + tile_cells, layout.height) - 1};
      grid::OccupancyGrid tile(map_options, layout.origin + res * Eigen::Vector2d(tx, ty), box.x1 - tx + 1,
                               box.y1 - ty + 1);
      for (std::size_t i = 0; i < placed.size(); ++i) {
        if (layout.footprints[i].empty() || !layout.footprints[i].Intersects(box)) continue;
        grid::InsertScan(*placed[i].scan, placed[i].pose, insertion, &tile);
      }
      const msg::OccupancyGrid part = tile.ToMessage();
      for (int y = 0; y < tile.height(); ++y) {
        std::copy_n(part.data.begin() + static_cast<std::ptrdiff_t>(y) * tile.width(), tile.width(),
                    message.data.begin() + static_cast<std::ptrdiff_t>(ty + y) * layout.width + tx);
      }
    }
  }
  return message;
}

}  // namespace semnav::slam
