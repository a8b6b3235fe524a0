#include "semnav/objects/semantic_map_render.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <opencv2/imgproc.hpp>

#include "semnav/objects/class_style.h"

namespace semnav::objects {
namespace {

const cv::Scalar kOccupied(0, 0, 0), kFree(255, 255, 255), kUnknown(205, 205, 205), kInk(30, 30, 30);

// Maps map-frame xy to image pixels: the grid's frame (origin pose), `scale` px per metre, y up.
struct Canvas {
  Pose3 T_grid_map;
  double px_per_m = 20.0;
  int height_px = 0;
  cv::Point2f ToPixel(const Eigen::Vector2d& p_map) const {
    const Eigen::Vector3d q = T_grid_map * Eigen::Vector3d(p_map.x(), p_map.y(), 0.0);
    return {static_cast<float>(q.x() * px_per_m), static_cast<float>(height_px - q.y() * px_per_m)};
  }
};

msg::OccupancyGrid CanvasGridForObjects(const std::vector<MappedObject>& objects) {
  Eigen::Vector2d lo(-1, -1), hi(1, 1);
  if (!objects.empty()) {
    lo = hi = objects.front().position.head<2>();
    for (const auto& o : objects) {
      lo = lo.cwiseMin(o.position.head<2>());
      hi = hi.cwiseMax(o.position.head<2>());
    }
    lo -= Eigen::Vector2d(1.5, 1.5);
    hi += Eigen::Vector2d(1.5, 1.5);
  }
  msg::OccupancyGrid grid;
  grid.info.resolution = 0.05f;
  grid.info.width = static_cast<std::uint32_t>(std::ceil((hi.x() - lo.x()) / 0.05));
  grid.info.height = static_cast<std::uint32_t>(std::ceil((hi.y() - lo.y()) / 0.05));
  grid.info.origin = Pose3::FromPose2(Pose2(lo.x(), lo.y(), 0.0));
  grid.data.assign(static_cast<std::size_t>(grid.info.width) * grid.info.height, msg::OccupancyGrid::kUnknown);
  return grid;
}

void DrawCells(cv::Mat& image, const msg::OccupancyGrid& grid, int scale, const SemanticMapRenderOptions& options) {
  for (std::uint32_t y = 0; y < grid.info.height; ++y) {
    for (std::uint32_t x = 0; x < grid.info.width; ++x) {
      const int v = grid.at(x, y);
      const cv::Scalar& colour = v >= options.occupied_threshold      ? kOccupied
                                 : (v >= 0 && v <= options.free_threshold) ? kFree
                                                                           : kUnknown;
      const int row = static_cast<int>(grid.info.height - 1 - y) * scale;
      cv::rectangle(image, cv::Rect(static_cast<int>(x) * scale, row, scale, scale), colour, cv::FILLED);
    }
  }
}

void DrawObject(cv::Mat& image, const Canvas& canvas, const MappedObject& o, double min_px) {
  const double min_m = min_px / canvas.px_per_m;
  const double sx = std::max(o.size.x(), min_m), sy = std::max(o.size.y(), min_m);
  // Footprint corners in the map frame; the yaw of the grid origin is applied by ToPixel.
  const Eigen::Vector2d c = o.position.head<2>();
  const Eigen::Vector2d ex(std::cos(o.yaw), std::sin(o.yaw)), ey(-ex.y(), ex.x());
  std::vector<cv::Point> corners;
  for (const auto& [a, b] : {std::pair{1, 1}, {-1, 1}, {-1, -1}, {1, -1}}) {
    corners.push_back(canvas.ToPixel(c + 0.5 * a * sx * ex + 0.5 * b * sy * ey));
  }
  cv::fillConvexPoly(image, corners, ClassColor(o.class_name), cv::LINE_AA);
  cv::polylines(image, corners, true, kInk, 1, cv::LINE_AA);
}

void DrawScaleBar(cv::Mat& image, double px_per_m) {
  // The largest of 0.5, 1, 2, 5, 10 ... metres that fits in a quarter of the width.
  double metres = 0.5;
  for (double candidate : {1.0, 2.0, 5.0, 10.0, 20.0, 50.0}) {
    if (candidate * px_per_m <= image.cols / 4.0) metres = candidate;
  }
  const int length = static_cast<int>(std::lround(metres * px_per_m));
  const cv::Point a(20, image.rows - 24), b(20 + length, image.rows - 24);
  cv::rectangle(image, cv::Rect(a.x - 8, a.y - 26, length + 16, 40), kFree, cv::FILLED);
  cv::line(image, a, b, kInk, 3);
  cv::line(image, a + cv::Point(0, -6), a + cv::Point(0, 6), kInk, 2);
  cv::line(image, b + cv::Point(0, -6), b + cv::Point(0, 6), kInk, 2);
  cv::putText(image, fmt::format("{:g} m", metres), a + cv::Point(0, -10), cv::FONT_HERSHEY_SIMPLEX, 0.55, kInk, 1,
              cv::LINE_AA);
}

cv::Mat Legend(const std::vector<MappedObject>& objects, int height) {
  std::map<std::string, int> counts;
  for (const auto& o : objects) ++counts[o.class_name];
  const int row_h = 28;
  cv::Mat panel(std::max(height, 60 + row_h * static_cast<int>(counts.size())), 230, CV_8UC3, kFree);
  cv::putText(panel, "Objects", {14, 30}, cv::FONT_HERSHEY_SIMPLEX, 0.7, kInk, 2, cv::LINE_AA);
  int y = 50;
  for (const auto& [name, count] : counts) {
    cv::rectangle(panel, cv::Rect(14, y, 22, 18), ClassColor(name), cv::FILLED);
    cv::rectangle(panel, cv::Rect(14, y, 22, 18), kInk, 1);
    cv::putText(panel, fmt::format("{} ({})", name, count), {46, y + 15}, cv::FONT_HERSHEY_SIMPLEX, 0.55, kInk, 1,
                cv::LINE_AA);
    y += row_h;
  }
  if (counts.empty()) cv::putText(panel, "(none)", {14, 68}, cv::FONT_HERSHEY_SIMPLEX, 0.55, kInk, 1, cv::LINE_AA);
  cv::line(panel, {0, 0}, {0, panel.rows - 1}, kInk, 1);
  return panel;
}

// The known part of the grid (plus the objects) with a 1 m margin: SLAM grids carry wide unknown
// borders that would shrink the map in the picture.
msg::OccupancyGrid CropToKnown(const msg::OccupancyGrid& grid, const std::vector<MappedObject>& objects) {
  long x0 = grid.info.width, y0 = grid.info.height, x1 = -1, y1 = -1;
  auto include = [&](long x, long y) {
    x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y);
  };
  for (std::uint32_t y = 0; y < grid.info.height; ++y) {
    for (std::uint32_t x = 0; x < grid.info.width; ++x) {
      if (grid.at(x, y) != msg::OccupancyGrid::kUnknown) include(x, y);
    }
  }
  const Pose3 T_grid_map = grid.info.origin.inverse();
  for (const auto& o : objects) {
    const Eigen::Vector3d q = T_grid_map * Eigen::Vector3d(o.position.x(), o.position.y(), 0.0);
    include(static_cast<long>(std::floor(q.x() / grid.info.resolution)),
            static_cast<long>(std::floor(q.y() / grid.info.resolution)));
  }
  if (x1 < 0) return grid;
  const long margin = static_cast<long>(std::ceil(1.0 / grid.info.resolution));
  x0 = std::max(0L, x0 - margin), y0 = std::max(0L, y0 - margin);
  x1 = std::min(static_cast<long>(grid.info.width) - 1, x1 + margin);
  y1 = std::min(static_cast<long>(grid.info.height) - 1, y1 + margin);
  msg::OccupancyGrid out = grid;
  out.info.width = static_cast<std::uint32_t>(x1 - x0 + 1);
  out.info.height = static_cast<std::uint32_t>(y1 - y0 + 1);
  out.info.origin = grid.info.origin * Pose3::FromPose2(Pose2(x0 * grid.info.resolution, y0 * grid.info.resolution, 0.0));
  out.data.resize(static_cast<std::size_t>(out.info.width) * out.info.height);
  for (std::uint32_t y = 0; y < out.info.height; ++y) {
    for (std::uint32_t x = 0; x < out.info.width; ++x) {
      out.at(x, y) = grid.at(static_cast<std::uint32_t>(x + x0), static_cast<std::uint32_t>(y + y0));
    }
  }
  return out;
}

}  // namespace

std::string SemanticMapRenderOptions::Validate() const {
  if (target_size < 50) return "target_size: must be >= 50";
  if (!(free_threshold >= 0 && occupied_threshold > free_threshold && occupied_threshold <= 100)) {
    return "free_threshold/occupied_threshold: need 0 <= free < occupied <= 100";
  }
  return {};
}

cv::Mat RenderSemanticMap(const msg::OccupancyGrid& input, const std::vector<MappedObject>& objects,
                          const SemanticMapRenderOptions& options) {
  const msg::OccupancyGrid grid =
      input.info.width > 0 && input.info.height > 0 ? CropToKnown(input, objects) : CanvasGridForObjects(objects);
  const int longest = static_cast<int>(std::max(grid.info.width, grid.info.height));
  const int scale = std::max(1, options.target_size / std::max(longest, 1));
  cv::Mat map(static_cast<int>(grid.info.height) * scale, static_cast<int>(grid.info.width) * scale, CV_8UC3);
  DrawCells(map, grid, scale, options);
  const Canvas canvas{grid.info.origin.inverse(), scale / static_cast<double>(grid.info.resolution), map.rows};
  // Large footprints first, so a cup on a table stays visible on top of it.
  std::vector<const MappedObject*> order;
  for (const MappedObject& o : objects) order.push_back(&o);
  std::stable_sort(order.begin(), order.end(), [](const MappedObject* a, const MappedObject* b) {
    return a->size.x() * a->size.y() > b->size.x() * b->size.y();
  });
  for (const MappedObject* o : order) DrawObject(map, canvas, *o, options.min_footprint_px);
  DrawScaleBar(map, canvas.px_per_m);
  const cv::Mat legend = Legend(objects, map.rows);
  cv::Mat out(std::max(map.rows, legend.rows), map.cols + legend.cols, CV_8UC3, kFree);
  map.copyTo(out(cv::Rect(0, 0, map.cols, map.rows)));
  legend.copyTo(out(cv::Rect(map.cols, 0, legend.cols, legend.rows)));
  return out;
}

}  // namespace semnav::objects
