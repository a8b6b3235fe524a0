#pragma once

// Monocular floor ray casting (seed 002 section 2.3, eq. 1-6): the bottom-centre pixel of the box
// (eq. 1-2: u = c_x, v = c_y + h / 2) is back-projected to a ray in the optical frame, rotated to the
// map frame (eq. 3 and the map <- camera rotation; semnav's optical-frame T_world_camera does both in
// one step), and intersected with the floor z = 0 (eq. 4-6: lambda = -z_c / r_z), valid only for
// lambda > 0 and a ray not parallel to the floor. Seed 002's plotting rules (section 3.3) are options:
// the bottom-centre pixel must lie in the bottom third of the image and at least 80 px from the left
// and right edges. semnav's own rules (PlottingRules::kSemnav) widen the band; far points are
// weighed down by their covariance instead (the ray-plane depth error grows ~ d^2 / (f h)), and a
// box whose implied metric size at the floor distance does not fit its class is rejected (the mono
// analogue of the depth lookup's size check: an object on a table, or a box not standing on the
// floor, projects far behind it and implies a giant).

#include <optional>
#include <string>

#include "semnav/messages/image.h"
#include "semnav/projection/class_priors.h"
#include "semnav/projection/observation.h"

namespace semnav::projection {

struct FloorRayOptions {
  // Seed 002 plotting rule 1: v of the bottom-centre pixel >= (1 - bottom_fraction) * height.
  // 1.0 disables the rule.
  double bottom_fraction = 1.0 / 3.0;
  // Seed 002 plotting rule 1: u at least this many pixels from the left and right edges; 0 disables.
  double side_margin_px = 80.0;
  // A box whose bottom edge is within this many pixels of the image's bottom border is cut by it: the
  // floor contact is below the image and the bottom-centre pixel is not on it (a near object, or a
  // blurred box running off the image; turning in place, such boxes all land on the floor band at
  // the image's bottom row and agree with each other). 0 disables (seed 002 plots them).
  double bottom_margin_px = 0.0;
  // Every *_px option is for an image this wide (seed 002 works on 640 px images) and scales with
  // the camera's width: 80 px is 40 px on a 320 px image. 0: the pixel options are absolute.
  double reference_width_px = 640.0;
  // A ray whose map-frame z component (unit ray) is above -min_ray_down is (near) parallel to the
  // floor, or points up: rejected (eq. 6 would divide by ~0).
  double min_ray_down = 0.02;
  double max_range = 12.0;  // m, horizontal distance camera -> floor point; farther -> rejected
  // Noise model for the covariance, propagated through the ray-plane intersection by a numerical
  // Jacobian: the bottom edge pixel jitters by pixel_sigma (vertically more, the box bottom is the
  // least stable edge), and the camera height by height_sigma.
  double pixel_sigma_u = 2.0;  // px
  double pixel_sigma_v = 4.0;  // px
  // Plus this fraction of the box height, vertically: detector box edges err in proportion to the
  // box (a 5 % edge error is 2 px on a 40 px box and 10 px on a 200 px one). 0 = seed 002's fixed noise.
  double relative_sigma_v = 0.0;
  // The gross-error mode (ObjectObservation::gross_covariance): the bottom edge off the floor contact
  // by up to this fraction of the box height (a box cut short by an occluder or the object's own
  // shadow, seed 002 section 3.3's second cluster), as a vertical pixel sigma. 0: no gross mode.
  double contact_error_fraction_v = 0.0;
  double height_sigma = 0.01;  // m
  double model_sigma = 0.05;   // m, isotropic: the contact point is not the object's centre
  double floor_z = 0.0;        // m, the floor plane in the map frame (seed 002: 0)
  // The box bottom is the object's front contact: move the point to the estimated centre
  // (class_priors.h) and lift it to half the class's typical height.
  CentreShiftOptions centre_shift;
  // Implied metric size of the box at the floor point's depth (class_priors.h); disabled in seed 002's
  // rules (the paper plots every box that passes the plotting rules).
  SizePlausibilityOptions size_check{.enabled = false};

  std::string Validate() const;
};

// Seed 002's plotting rules (the defaults above: bottom third, 80 px margins, fixed pixel noise, no
// size check) or semnav's: the whole image (every floor point below the horizon), 20 px margins (a
// box cut by the border has no bottom-centre), points at most 6 m away, box-relative pixel noise
// (relative_sigma_v 0.05) and the implied-size check.
enum class PlottingRules { kSeed002, kSemnav };
void ApplyPlottingRules(PlottingRules rules, FloorRayOptions& options);

class FloorRayProjector {
 public:
  explicit FloorRayProjector(const FloorRayOptions& options);

  // The floor point under the box's bottom-centre pixel, or nullopt (plotting rules, ray above the
  // horizon, behind the camera, too far).
  std::optional<ObjectObservation> Project(const msg::Detection2D& detection, const CameraView& view) const;

  // Eq. 3-6 alone: the floor point of `pixel`, or nullopt when lambda <= 0 or the ray is near
  // parallel to the floor.
  std::optional<Eigen::Vector3d> IntersectFloor(const Eigen::Vector2d& pixel, const PinholeCamera& camera,
                                                const Pose3& T_world_camera) const;
  // Seed 002 plotting rule 1 (and bottom_margin_px) for a bottom-centre pixel in an image of the
  // given size.
  bool PassesPlottingRules(const Eigen::Vector2d& pixel, int width, int height) const;
  // Camera width / reference_width_px: what the *_px options are multiplied by (1 when absolute).
  double PixelScale(int width) const;

 private:
  FloorRayOptions options_;
};

}  // namespace semnav::projection
