#pragma once

// Typical object sizes per COCO class, and the surface-to-centre correction built on them.
// Every projector sees the object's near side only: the depth at the box centre is a point on the
// front surface, the box's bottom edge is the front contact with the floor, and a single view's point
// cloud covers the faces turned towards the camera. The object's centre lies farther along the
// (horizontal) viewing direction by half the object's extent along it. For a box of lateral width W
// (measured, metres) of a class whose typical footprint is a x b (a >= b), two views are possible:
// its long side faces the camera (the object is W / a times the typical size and extends W b / a
// along the ray) or its short side does (W / b times, extends W a / b). They are mixed by the
// plausibility of their scale under a log-normal size prior: a square footprint (chair, bin) extends
// as far as it is wide either way; a couch 0.8 m wide is seen end-on (1.8 m deep), 1.8 m wide
// face-on (0.8 m deep). The mixture's spread goes into the covariance along the ray.

#include <Eigen/Core>
#include <string>

#include "semnav/projection/observation.h"

namespace semnav::projection {

// Typical size (x along the object's yaw, y, z) of a COCO class, metres; a 0.4 m cube when unknown.
Eigen::Vector3d DefaultClassSize(const std::string& class_name);

struct CentreShiftOptions {
  bool enabled = true;
  double max_shift = 1.2;       // m, cap on the shift (half the diagonal of a large bed)
  double relative_sigma = 0.3;  // sigma of the shift along the ray, as a fraction of the shift
  double size_log_sigma = 0.25; // spread of real sizes around the class's typical size (log scale)
};

// Moves `observation` (a point on the object's near side) along the horizontal direction from
// `camera_position` by half the assumed extent along the ray minus `visible_depth` / 2 (the extent
// along the ray already covered by the measurement; 0 for a single surface point), and inflates the
// covariance along that direction. `lateral_width` is the object's measured width across the ray.
void ShiftSurfaceToCentre(ObjectObservation& observation, const Eigen::Vector3d& camera_position,
                          double lateral_width, double visible_depth, const CentreShiftOptions& options);

}  // namespace semnav::projection
