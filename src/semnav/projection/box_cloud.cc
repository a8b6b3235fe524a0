#include "semnav/projection/box_cloud.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>
#include <unordered_map>

#include "semnav/core/error.h"

namespace semnav::projection {

std::string BoxCloudOptions::Validate() const {
  if (stride < 1) return "stride: must be >= 1";
  if (!(min_depth >= 0.0 && max_depth > min_depth)) return "min_depth/max_depth: need 0 <= min_depth < max_depth";
  if (!(central_fraction > 0.0 && central_fraction <= 1.0)) return "central_fraction: must be in (0, 1]";
  if (!(voxel_size > 0.0)) return "voxel_size: must be > 0";
  if (min_points < 1) return "min_points: must be >= 1";
  if (!(pixel_sigma >= 0.0 && depth_sigma_base >= 0.0 && depth_sigma_quadratic >= 0.0 && model_sigma >= 0.0)) {
    return "pixel_sigma/depth_sigma_*/model_sigma: must be >= 0";
  }
  if (!(cluster.bin_size > 0.0)) return "cluster.bin_size: must be > 0";
  return {};
}

namespace {

// The cloud's extent across and along the horizontal viewing direction, then the centre shift.
void ShiftCloudCentre(ObjectObservation& observation, const std::vector<Eigen::Vector3d>& points,
                      const Eigen::Vector3d& camera_position, const CentreShiftOptions& options) {
  Eigen::Vector2d along = (observation.position - camera_position).head<2>();
  if (along.norm() < 1e-6) return;
  along.normalize();
  const Eigen::Vector2d across(-along.y(), along.x());
  double a_lo = std::numeric_limits<double>::infinity(), a_hi = -a_lo, c_lo = a_lo, c_hi = -a_lo;
  for (const auto& p : points) {
    const double a = p.head<2>().dot(along);
    const double c = p.head<2>().dot(across);
    a_lo = std::min(a_lo, a);
    a_hi = std::max(a_hi, a);
    c_lo = std::min(c_lo, c);
    c_hi = std::max(c_hi, c);
  }
  ShiftSurfaceToCentre(observation, camera_position, c_hi - c_lo, a_hi - a_lo, options);
}

}  // namespace

BoxCloudProjector::BoxCloudProjector(const BoxCloudOptions& options) : options_(options) {
  const std::string problem = options_.Validate();
  SEMNAV_CHECK(problem.empty(), "BoxCloudOptions: " + problem);
}

std::vector<Eigen::Vector3d> BoxCloudProjector::ClusterPoints(const msg::BoundingBox2D& box, const cv::Mat& depth_m,
                                                             const CameraView& view) const {
  SEMNAV_CHECK(depth_m.type() == CV_32FC1, "depth image must be CV_32FC1 metres");
  const int u_begin = std::max(0, static_cast<int>(std::floor(box.min_x())));
  const int u_end = std::min(depth_m.cols, static_cast<int>(std::ceil(box.max_x())));
  const int v_begin = std::max(0, static_cast<int>(std::floor(box.min_y())));
  const int v_end = std::min(depth_m.rows, static_cast<int>(std::ceil(box.max_y())));
  const double hw = 0.5 * options_.central_fraction * box.size_x;
  const double hh = 0.5 * options_.central_fraction * box.size_y;
  std::vector<float> central;
  for (int v = v_begin; v < v_end; v += options_.stride) {
    for (int u = u_begin; u < u_end; u += options_.stride) {
      const float z = depth_m.at<float>(v, u);
      if (Usable(z) && std::abs(u - box.center_x) <= hw && std::abs(v - box.center_y) <= hh) {
        central.push_back(z);
      }
    }
  }
  const internal::DepthInterval object = internal::NearestDominantCluster(central, options_.cluster);
  const Pose3 T_world_camera = view.T_world_camera();
  std::vector<Eigen::Vector3d> points;
  for (int v = v_begin; v < v_end; v += options_.stride) {
    for (int u = u_begin; u < u_end; u += options_.stride) {
      const float z = depth_m.at<float>(v, u);
      if (!Usable(z) || !object.Contains(z)) continue;
      // Seed 003 eq. 11 (OpenCV convention: integer coordinates are pixel centres), then seed 001 eq. 1.
      const Eigen::Vector3d p_world = T_world_camera * view.camera.BackProject(Eigen::Vector2d(u, v), z);
      if (options_.floor_clearance >= 0.0 && p_world.z() < options_.floor_clearance) continue;
      points.push_back(p_world);
    }
  }
  return VoxelDownsample(points, options_.voxel_size);
}

std::optional<ObjectObservation> BoxCloudProjector::Project(const msg::Detection2D& detection,
                                                           const msg::DepthImage& depth, const CameraView& view,
                                                           BoxCloud* cloud) const {
  std::vector<Eigen::Vector3d> points = ClusterPoints(detection.bbox, depth.depth_m, view);
  if (static_cast<int>(points.size()) < options_.min_points) return std::nullopt;
  const OrientedBox box = FitOrientedBox(points);
  const Pose3 T_world_camera = view.T_world_camera();
  const Eigen::Vector3d center_camera = T_world_camera.inverse() * box.center;
  const double z = std::max(center_camera.z(), options_.min_depth);
  const Eigen::Vector2d pixel(detection.bbox.center_x, detection.bbox.center_y);
  const double sigma_z = options_.depth_sigma_base + options_.depth_sigma_quadratic * z * z;
  Eigen::Matrix3d covariance_camera =
      BackProjectionCovariance(view.camera.intrinsics(), pixel, z, options_.pixel_sigma, sigma_z);
  covariance_camera += options_.model_sigma * options_.model_sigma * Eigen::Matrix3d::Identity();
  ObjectObservation observation;
  observation.class_name = detection.class_name;
  observation.class_id = detection.class_id;
  observation.score = detection.score;
  observation.position = box.center;
  observation.covariance = CovarianceToWorld(T_world_camera, covariance_camera);
  observation.size = box.size;
  observation.yaw = box.yaw;
  observation.has_extent = true;
  ShiftCloudCentre(observation, points, T_world_camera.translation(), options_.centre_shift);
  if (cloud != nullptr) cloud->points_world = std::move(points);
  return observation;
}

OrientedBox FitOrientedBox(const std::vector<Eigen::Vector3d>& points) {
  OrientedBox box;
  if (points.empty()) return box;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : points) mean += p.head<2>();
  mean /= static_cast<double>(points.size());
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  for (const auto& p : points) {
    const Eigen::Vector2d d = p.head<2>() - mean;
    scatter += d * d.transpose();
  }
  // Principal axis of the footprint (eigenvector of the largest eigenvalue; Eigen sorts ascending).
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(scatter);
  const Eigen::Vector2d axis = solver.eigenvectors().col(1);
  double yaw = std::atan2(axis.y(), axis.x());
  if (yaw <= -M_PI / 2) yaw += M_PI;
  if (yaw > M_PI / 2) yaw -= M_PI;
  const Eigen::Vector2d ex(std::cos(yaw), std::sin(yaw));
  const Eigen::Vector2d ey(-ex.y(), ex.x());
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (const auto& p : points) {
    const Eigen::Vector3d q(p.head<2>().dot(ex), p.head<2>().dot(ey), p.z());
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  const Eigen::Vector3d mid = 0.5 * (lo + hi);
  box.center = Eigen::Vector3d(mid.x() * ex.x() + mid.y() * ey.x(), mid.x() * ex.y() + mid.y() * ey.y(), mid.z());
  box.size = hi - lo;
  box.yaw = yaw;
  return box;
}

std::vector<Eigen::Vector3d> VoxelDownsample(const std::vector<Eigen::Vector3d>& points, double leaf) {
  struct Cell {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    int count = 0;
  };
  struct KeyHash {
    std::size_t operator()(const Eigen::Vector3i& k) const noexcept {
      return (static_cast<std::size_t>(k.x()) * 73856093u) ^ (static_cast<std::size_t>(k.y()) * 19349663u) ^
             (static_cast<std::size_t>(k.z()) * 83492791u);
    }
  };
  struct KeyEqual {
    bool operator()(const Eigen::Vector3i& a, const Eigen::Vector3i& b) const { return a == b; }
  };
  std::unordered_map<Eigen::Vector3i, Cell, KeyHash, KeyEqual> cells;
  cells.reserve(points.size());
  for (const auto& p : points) {
    const Eigen::Vector3i key = (p / leaf).array().floor().cast<int>();
    Cell& cell = cells[key];
    cell.sum += p;
    ++cell.count;
  }
  std::vector<Eigen::Vector3d> out;
  out.reserve(cells.size());
  for (const auto& [key, cell] : cells) out.push_back(cell.sum / cell.count);
  // Hash order is not stable across libraries: sort so results are reproducible.
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) {
    return std::tie(a.x(), a.y(), a.z()) < std::tie(b.x(), b.y(), b.z());
  });
  return out;
}

}  // namespace semnav::projection
