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
#include <optional>
#include <string>

#include "semnav/messages/image.h"
#include "semnav/projection/observation.h"

namespace semnav::projection {

// Typical size (x along the object's yaw, y, z) of a COCO class, metres; a 0.4 m cube when unknown.
Eigen::Vector3d DefaultClassSize(const std::string& class_name);
// The same, nullopt for a class without a typical size.
std::optional<Eigen::Vector3d> KnownClassSize(const std::string& class_name);

// Metric size plausibility of a detection box at a candidate depth. A box of w x h pixels whose
// content lies at depth z spans W = w z / f_x by H = h z / f_y metres (pinhole model). An upright
// object with a typical footprint a x b (a >= b) and height c spans, from any yaw, a width between
// b (seen end-on) and the footprint diagonal, and a height between c (seen level) and c + a (seen from
// above, its top surface adds up to its length). A depth at which the box is far outside these
// ranges is not the object's: an occluder in front of it (the box looks too small) or the
// background behind a misplaced box (too large). Each dimension's log-distance outside its range is
// normalised by the spread of real sizes (log_sigma); their sum of squares is a chi-square with
// 2 dof. A box edge at the image border is truncated: that dimension can only be too large.
struct SizePlausibilityOptions {
  bool enabled = true;
  double log_sigma = 0.3;   // real instances vary around the typical size by ~35 %
  double max_chi2 = 9.21;   // chi-square 2 dof, 99 %: above, the depth is rejected
  double border_px = 2.0;   // an edge this near the image border is truncated
};

// The chi-square value above (0 when plausible, or for a class without a typical size).
double SizeImplausibility(const std::string& class_name, const msg::BoundingBox2D& box, double depth,
                          const PinholeCamera& camera, const SizePlausibilityOptions& options);

struct CentreShiftOptions {
  bool enabled = true;
  double max_shift = 1.2;       // m, cap on the shift (half the diagonal of a large bed)
  double relative_sigma = 0.3;  // sigma of the shift along the ray, as a fraction of the shift
  double size_log_sigma = 0.25; // spread of real sizes around the class's typical size (log scale)
  double border_px = 2.0;       // a box edge this near the image's left or right border is cut (CutBySides)
};

// Moves `observation` (a point on the object's near side) along the horizontal direction from
// `camera_position` by half the assumed extent along the ray minus `visible_depth` / 2 (the extent
// along the ray already covered by the measurement; 0 for a single surface point), and inflates the
// covariance along that direction. `lateral_width` is the object's measured width across the ray;
// `width_truncated`: only a lower bound of it (the box is cut by the image's side).
void ShiftSurfaceToCentre(ObjectObservation& observation, const Eigen::Vector3d& camera_position, double lateral_width,
                          double visible_depth, const CentreShiftOptions& options, bool width_truncated = false);

// Whether the box touches the image's left or right border (CentreShiftOptions::border_px): the object's
// width is then more than the box shows.
bool CutBySides(const msg::BoundingBox2D& box, int image_width, const CentreShiftOptions& options);

}  // namespace semnav::projection
