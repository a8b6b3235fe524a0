#pragma once

// "Should this object have been seen in this frame, and how surely?" The existence score of a
// hypothesis counts hits against expected-but-missed views; a view is expected only when the object's
// reference point projects into the part of the image where a detection would have been turned into
// an observation, lies within the sensing range, and is not hidden by the occupancy grid (an occupied
// cell on the camera's line of sight, seed 000's laser map). How much a miss says is the view's
// detection quality in [0, 1]: the detection probability of a real detector falls for objects that
// are small in the image (COCO's "small" objects, under 32 px at 640, have about half the recall of
// large ones), cut by the image border, or partly hidden. The quality is the product of three
// factors, each computed from the object's typical size placed at the hypothesis:
//   size        its projected size (the larger of height and mean footprint side) as a fraction of the image height, ramped from
//               min_height_fraction (0) to full_height_fraction (1);
//   truncation  (fraction of its silhouette inside the image)^truncation_exponent;
//   occlusion   the fraction of its silhouette the depth image shows unoccluded (nothing nearer than
//               its centre plane by more than occlusion_tolerance + half its length), ramped from
//               min_visible_fraction (0) to full_visible_fraction (1).
// and the quality falls linearly with range from full_quality_range to max_range.
// The silhouette is sampled as a grid on the vertical plane through the centre facing the camera.

#include <Eigen/Core>
#include <string>

#include "semnav/messages/image.h"
#include "semnav/messages/occupancy_grid.h"
#include "semnav/projection/observation.h"

namespace semnav::objects {

struct VisibilityOptions {
  double min_range = 0.5;      // m, camera to object (nearer objects overflow the image)
  double max_range = 5.0;      // m, farther objects are too small to be detected reliably
  double full_quality_range = 3.0;  // m, from here to max_range a miss counts linearly less
  double image_margin_px = 20.0;
  // Only this bottom fraction of the image counts (seed 002 plotting rule for monocular: 1/3), and
  // only this far from the sides; `use_floor_point` tests the object's floor contact point (x, y, 0),
  // as the monocular projector uses the box bottom, instead of its centre.
  double bottom_fraction = 1.0;
  double side_margin_px = 0.0;
  bool use_floor_point = false;
  // > 0: image_margin_px and side_margin_px are for an image this wide and scale with the camera's
  // width (the monocular projector's convention, projection::FloorRayOptions::reference_width_px);
  // 0: absolute pixels.
  double reference_width_px = 0.0;
  // Depth occlusion: a silhouette sample whose measured depth is more than this (plus half the
  // object's length: its own front surface) nearer than the centre plane is hidden. Samples without
  // depth (holes) say nothing; a view with no sample measured is not expected (cannot tell).
  double occlusion_tolerance = 0.4;  // m
  double min_visible_fraction = 0.25;
  double full_visible_fraction = 0.75;
  double min_height_fraction = 0.02;
  double full_height_fraction = 0.08;
  double truncation_exponent = 2.0;
  // Views of lower quality are not expected at all.
  double min_quality = 0.05;
  // Grid occlusion: occupied cells (value >= occupied_threshold) on the line of sight, ignoring the
  // last `object_clearance` metres (the object's own cells).
  int occupied_threshold = 65;
  double object_clearance = 0.5;  // m

  std::string Validate() const;
};

// The view's detection quality for an object of typical `size` (x, y along its axes, z up) at
// `object_position`; 0 when it is not expected at all. `depth` and `grid` may be null (not available).
double ExpectedDetectionQuality(const Eigen::Vector3d& object_position, const Eigen::Vector3d& size,
                                const projection::CameraView& view, const msg::DepthImage* depth,
                                const msg::OccupancyGrid* grid, const VisibilityOptions& options);

// True when an occupied cell lies on the segment from `from` to `to` (map frame xy), the last
// `clearance` metres before `to` excluded. Cells outside the grid count as free.
bool GridLineBlocked(const msg::OccupancyGrid& grid, const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                     double clearance, int occupied_threshold);

}  // namespace semnav::objects
