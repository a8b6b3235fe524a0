#pragma once

// "Should this object have been seen in this frame?" The existence score of a hypothesis counts
// hits against expected-but-missed views; a view is expected only when the object's reference
// point projects into the part of the image where a detection would have been turned into an
// observation, lies within the sensing range, and is not hidden: by the depth image (something
// measurably nearer at its pixel) or by the occupancy grid (an occupied cell on the camera's line
// of sight, seed 000's laser map).

#include <Eigen/Core>
#include <string>

#include "semnav/messages/image.h"
#include "semnav/messages/occupancy_grid.h"
#include "semnav/projection/observation.h"

namespace semnav::objects {

struct VisibilityOptions {
  double min_range = 0.5;      // m, camera to object (nearer objects overflow the image)
  double max_range = 5.0;      // m, farther objects are too small to be detected reliably
  double image_margin_px = 20.0;
  // Only this bottom fraction of the image counts (seed 002 plotting rule for monocular: 1/3), and
  // only this far from the sides; `use_floor_point` tests the object's floor contact point (x, y, 0),
  // as the monocular projector uses the box bottom, instead of its centre.
  double bottom_fraction = 1.0;
  double side_margin_px = 0.0;
  bool use_floor_point = false;
  // Depth occlusion: the measured depth at the object's pixel is more than this nearer than the
  // object's centre -> hidden. No depth there (hole) -> not expected (cannot tell).
  double occlusion_tolerance = 0.4;  // m
  // Grid occlusion: occupied cells (value >= occupied_threshold) on the line of sight, ignoring the
  // last `object_clearance` metres (the object's own cells).
  int occupied_threshold = 65;
  double object_clearance = 0.5;  // m

  std::string Validate() const;
};

// `depth` and `grid` may be null (not available).
bool ExpectedVisible(const Eigen::Vector3d& object_position, const projection::CameraView& view,
                     const msg::DepthImage* depth, const msg::OccupancyGrid* grid, const VisibilityOptions& options);

// True when an occupied cell lies on the segment from `from` to `to` (map frame xy), the last
// `clearance` metres before `to` excluded. Cells outside the grid count as free.
bool GridLineBlocked(const msg::OccupancyGrid& grid, const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                     double clearance, int occupied_threshold);

}  // namespace semnav::objects
