#pragma once

// RGB-D depth lookup: one world point per detection from the depth image.
//  * kGaussian (seed 004): the depth at the box centre through an n x n Gaussian (n = 7 in the paper),
//    renormalised over the valid pixels of the window so holes do not pull the depth towards 0.
//  * kRobustMedian: the median of the valid depths of the box's central region after rejecting the
//    background (nearest dominant depth mode, internal/depth_cluster.h). Survives a hole or a
//    background pixel at the exact centre (a chair's backrest, a mug's handle gap).
// Both depths are checked against the class's metric size (class_priors.h, SizePlausibility): a
// depth at which the box would be far too small or too large for its class is an occluder or the
// background, not the object. The robust median then tries the next depth cluster behind (up to
// max_clusters, nearest first); a detection without a plausible depth projects nothing.
// The pixel goes to the camera frame by seed 003 eq. 11 (PinholeCamera::BackProject) and to the world
// by seed 000 eq. 8-9. Holes (0 / NaN) and depths outside [min_depth, max_depth] are skipped.

#include <cmath>
#include <functional>
#include <optional>
#include <string>

#include "semnav/messages/image.h"
#include "semnav/projection/class_priors.h"
#include "semnav/projection/internal/depth_cluster.h"
#include "semnav/projection/observation.h"

namespace semnav::projection {

struct DepthLookupOptions {
  enum class Method { kGaussian, kRobustMedian };
  Method method = Method::kRobustMedian;
  int gaussian_size = 7;          // n of the n x n window (seed 004: 7); odd, >= 1
  double gaussian_sigma = 0.0;    // px; <= 0: OpenCV's default for the size (1.4 px for n = 7)
  // kGaussian fails when less than this fraction of the window's weight falls on valid pixels.
  double min_valid_weight = 0.3;
  double central_fraction = 0.5;  // kRobustMedian: width and height of the central region / box
  int min_valid_pixels = 5;       // kRobustMedian: fewer valid depths in the region -> no point
  double min_depth = 0.2;         // m
  double max_depth = 8.0;         // m
  // Noise model, propagated to the point covariance (observation.h, BackProjectionCovariance):
  double pixel_sigma = 2.0;             // px, box centre jitter
  double depth_sigma_base = 0.01;       // m
  double depth_sigma_quadratic = 0.005; // m per m^2: Kinect-type sensors degrade with z^2
  // Isotropic sigma for what the sensor model does not see: the point lies on the object's surface,
  // not at its centre, and the box centre is not the object's centre.
  double model_sigma = 0.05;            // m
  internal::DepthClusterOptions cluster;
  // The depth is the object's front surface: move the point to the estimated centre (class_priors.h).
  CentreShiftOptions centre_shift;
  SizePlausibilityOptions size_plausibility;
  int max_clusters = 3;  // kRobustMedian: depth clusters tried, nearest first, for a plausible size

  // Empty when valid, else what is wrong (field: reason).
  std::string Validate() const;
};

class DepthLookupProjector {
 public:
  explicit DepthLookupProjector(const DepthLookupOptions& options);

  // nullopt when the box has no usable depth.
  std::optional<ObjectObservation> Project(const msg::Detection2D& detection, const msg::DepthImage& depth,
                                           const CameraView& view) const;
  // The depth (z along the optical axis, metres) the lookup assigns to the box, or nullopt.
  // `plausible` (may be empty: anything goes) accepts or rejects a candidate depth.
  using DepthTest = std::function<bool(double)>;
  std::optional<double> LookupDepth(const msg::BoundingBox2D& box, const cv::Mat& depth_m,
                                    const DepthTest& plausible = {}) const;

 private:
  std::optional<double> GaussianDepth(const msg::BoundingBox2D& box, const cv::Mat& depth_m) const;
  std::optional<double> RobustMedianDepth(const msg::BoundingBox2D& box, const cv::Mat& depth_m,
                                          const DepthTest& plausible) const;
  bool Usable(float z) const { return std::isfinite(z) && z >= options_.min_depth && z <= options_.max_depth; }

  DepthLookupOptions options_;
  cv::Mat gaussian_weights_;  // CV_64F, gaussian_size x gaussian_size
};

}  // namespace semnav::projection
