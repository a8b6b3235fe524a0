#pragma once

// RGB-D box point cloud (seed 001 (1)-(4), seed 003 eq. 11): back-project the pixels of a detection
// box, keep the object's depth cluster, move the points to the world (seed 001 eq. 1, P^W = T_n P),
// voxel-downsample them (seed 001 / seed 003's voxel filter), and summarise them as an oriented box:
// centre, extent, and the yaw of the cloud's ground-plane principal axis (seed 001 builds its box in
// a gravity-aligned Manhattan frame, eq. 2-3; for one view the footprint's PCA gives that yaw).

#include <Eigen/Core>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "semnav/messages/image.h"
#include "semnav/projection/class_priors.h"
#include "semnav/projection/internal/depth_cluster.h"
#include "semnav/projection/observation.h"

namespace semnav::projection {

struct BoxCloudOptions {
  int stride = 2;                 // px between sampled pixels (both axes); 1 = every pixel
  double min_depth = 0.2;         // m
  double max_depth = 8.0;         // m
  // The object's depth cluster is found among the depths of this central part of the box (seed 001:
  // the object sits at the centre of its box and fills most of it), then applied to the whole box.
  double central_fraction = 0.5;
  double voxel_size = 0.03;       // m, voxel-grid leaf (seed 003 uses 0.10 for whole rooms)
  int min_points = 10;            // after downsampling; fewer -> no observation
  // World points lower than this are floor seen through the box, not the object (REP-103 z up, the
  // floor at z = 0); a negative value keeps everything.
  double floor_clearance = 0.03;  // m
  // Point covariance: the centre's back-projection noise plus an isotropic model term.
  double pixel_sigma = 2.0;             // px
  double depth_sigma_base = 0.01;       // m
  double depth_sigma_quadratic = 0.005; // m per m^2
  double model_sigma = 0.05;            // m
  internal::DepthClusterOptions cluster;
  // One view covers the near faces only: move the centre by the unseen part of the assumed extent
  // along the viewing ray (class_priors.h).
  CentreShiftOptions centre_shift;

  std::string Validate() const;
};

// The cloud itself, for callers that want more than the summary (rendering, tests).
struct BoxCloud {
  std::vector<Eigen::Vector3d> points_world;  // after clustering, floor removal and voxel filter
};

class BoxCloudProjector {
 public:
  explicit BoxCloudProjector(const BoxCloudOptions& options);

  std::optional<ObjectObservation> Project(const msg::Detection2D& detection, const msg::DepthImage& depth,
                                           const CameraView& view, BoxCloud* cloud = nullptr) const;

 private:
  bool Usable(float z) const { return std::isfinite(z) && z >= options_.min_depth && z <= options_.max_depth; }
  std::vector<Eigen::Vector3d> ClusterPoints(const msg::BoundingBox2D& box, const cv::Mat& depth_m,
                                             const CameraView& view) const;

  BoxCloudOptions options_;
};

// Oriented box of a point set: yaw of the principal axis of the xy footprint, extents along it, its
// perpendicular and z, and the box centre. Exposed for tests and for fusing clouds over frames.
struct OrientedBox {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  double yaw = 0.0;  // in (-pi/2, pi/2]: a box is symmetric under a half turn
};
OrientedBox FitOrientedBox(const std::vector<Eigen::Vector3d>& points);

// Voxel-grid filter: one point (the mean) per occupied voxel of edge `leaf`.
std::vector<Eigen::Vector3d> VoxelDownsample(const std::vector<Eigen::Vector3d>& points, double leaf);

}  // namespace semnav::projection
