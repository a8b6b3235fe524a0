#pragma once

// Simple-polygon queries on 2D points (room outlines, footprints). Hand-rolled rather than
// cv::pointPolygonTest because that works on float contours and would make core depend on OpenCV
// for two loops.

#include <Eigen/Core>
#include <vector>

namespace semnav {

// Even-odd rule (W. R. Franklin's crossing test); a polygon with fewer than 3 vertices contains nothing.
bool PolygonContains(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& p);

// Distance from p to the polygon's boundary, 0 inside; +infinity for an empty polygon.
double DistanceToPolygon(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& p);

}  // namespace semnav
