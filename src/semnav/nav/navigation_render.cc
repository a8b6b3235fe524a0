#include "semnav/nav/navigation_render.h"

#include <fmt/format.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "semnav/objects/class_style.h"

namespace semnav::nav {
namespace {

constexpr int kCaptionHeight = 46;

struct Canvas {
  cv::Mat image;
  const grid::OccupancyGrid* grid = nullptr;
  int scale = 1;
  // World point -> pixel (y flipped: north up), below the caption band.
  cv::Point Px(const Eigen::Vector2d& p) const {
    const Eigen::Vector2d c = (p - grid->origin()) / grid->resolution() * scale;
    return {static_cast<int>(std::lround(c.x())),
            kCaptionHeight + grid->height() * scale - static_cast<int>(std::lround(c.y()))};
  }
};

void DrawGrid(Canvas& canvas) {
  const grid::OccupancyGrid& g = *canvas.grid;
  for (int y = 0; y < g.height(); ++y) {
    for (int x = 0; x < g.width(); ++x) {
      const grid::CellState s = g.State({x, y});
      const int v = s == grid::CellState::kOccupied ? 0 : s == grid::CellState::kFree ? 255 : 205;
      const int row = kCaptionHeight + (g.height() - 1 - y) * canvas.scale;
      cv::rectangle(canvas.image, cv::Rect(x * canvas.scale, row, canvas.scale, canvas.scale), cv::Scalar(v, v, v),
                    cv::FILLED);
    }
  }
}

void DrawObject(Canvas& canvas, const MappedObject& o, bool highlighted) {
  std::vector<cv::Point> corners;
  const double c = std::cos(o.yaw), s = std::sin(o.yaw);
  const double hx = std::max(0.5 * o.size.x(), 0.05), hy = std::max(0.5 * o.size.y(), 0.05);
  for (const auto& [a, b] : {std::pair{hx, hy}, {-hx, hy}, {-hx, -hy}, {hx, -hy}}) {
    corners.push_back(canvas.Px(o.position.head<2>() + Eigen::Vector2d(c * a - s * b, s * a + c * b)));
  }
  cv::fillConvexPoly(canvas.image, corners, objects::ClassColor(o.class_name), cv::LINE_AA);
  cv::polylines(canvas.image, corners, true, highlighted ? cv::Scalar(0, 0, 255) : cv::Scalar(60, 60, 60),
                highlighted ? 3 : 1, cv::LINE_AA);
  cv::putText(canvas.image, o.class_name, corners[0] + cv::Point(2, -2), cv::FONT_HERSHEY_SIMPLEX, 0.35,
              cv::Scalar(40, 40, 40), 1, cv::LINE_AA);
}

void DrawPose(Canvas& canvas, const Pose2& pose, const cv::Scalar& color, const char* label) {
  const cv::Point p = canvas.Px(pose.translation());
  const cv::Point tip =
      canvas.Px(pose.translation() + 0.5 * Eigen::Vector2d(std::cos(pose.theta()), std::sin(pose.theta())));
  cv::circle(canvas.image, p, 7, color, cv::FILLED, cv::LINE_AA);
  cv::arrowedLine(canvas.image, p, tip, color, 2, cv::LINE_AA, 0, 0.3);
  cv::putText(canvas.image, label, p + cv::Point(9, 14), cv::FONT_HERSHEY_SIMPLEX, 0.5, color, 1, cv::LINE_AA);
}

void DrawScaleBar(Canvas& canvas) {
  const int one_metre = static_cast<int>(std::lround(canvas.scale / canvas.grid->resolution()));
  const cv::Point a(10, canvas.image.rows - 12), b(10 + one_metre, canvas.image.rows - 12);
  cv::line(canvas.image, a, b, cv::Scalar(0, 0, 0), 3);
  cv::putText(canvas.image, "1 m", b + cv::Point(6, 5), cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 0), 1,
              cv::LINE_AA);
}

}  // namespace

cv::Mat RenderNavigation(const SemanticMap& map, const NavigationResult* result, int target_width) {
  Canvas canvas;
  canvas.grid = &map.grid;
  canvas.scale = std::max(1, target_width / std::max(1, map.grid.width()));
  canvas.image = cv::Mat(kCaptionHeight + map.grid.height() * canvas.scale,
                         std::max(map.grid.width() * canvas.scale, 400), CV_8UC3, cv::Scalar(255, 255, 255));
  DrawGrid(canvas);
  for (const MappedObject& o : map.objects) {
    DrawObject(canvas, o, result && !result->target.is_room && o.id == result->target.id);
  }
  for (const DoorPlate& plate : map.door_plates) {
    const cv::Point p = canvas.Px(plate.position.head<2>());
    const bool chosen = result && result->target.is_room && result->target.room == plate.number;
    cv::rectangle(canvas.image, p - cv::Point(4, 4), p + cv::Point(4, 4),
                  chosen ? cv::Scalar(0, 0, 255) : cv::Scalar(160, 0, 160), cv::FILLED);
    cv::putText(canvas.image, plate.number, p + cv::Point(6, -4), cv::FONT_HERSHEY_SIMPLEX, 0.45,
                cv::Scalar(160, 0, 160), 1, cv::LINE_AA);
  }
  if (result != nullptr) {
    std::vector<cv::Point> path;
    for (const Pose2& p : result->path.poses) path.push_back(canvas.Px(p.translation()));
    cv::polylines(canvas.image, path, false, cv::Scalar(255, 90, 0), 3, cv::LINE_AA);
    DrawPose(canvas, result->start, cv::Scalar(0, 160, 0), "start");
    DrawPose(canvas, result->goal, cv::Scalar(0, 0, 220), "goal");
    cv::putText(canvas.image, fmt::format("\"{}\" -> {:.1f} m", result->command, result->path.length_m), {8, 18},
                cv::FONT_HERSHEY_SIMPLEX, 0.55, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    cv::putText(canvas.image, result->target.reason.substr(0, 160), {8, 38}, cv::FONT_HERSHEY_SIMPLEX, 0.4,
                cv::Scalar(60, 60, 60), 1, cv::LINE_AA);
  }
  DrawScaleBar(canvas);
  return canvas.image;
}

}  // namespace semnav::nav
