#include "demo_pipeline.h"

#include "build_map_sources.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <random>

#include "semnav/io/carmen_log.h"
#include "semnav/io/tum_trajectory.h"
#include "semnav/objects/map_builder.h"
#include "semnav/projection/depth_lookup.h"
#include "semnav/sim/robot.h"
#include "semnav/sim/scene.h"
#include "semnav/sim/sensors.h"
#include "semnav/slam/scan_matcher.h"
#include "semnav/slam/scan_points.h"
#include "semnav/slam/slam_runner.h"

namespace semnav::cli::demo {
namespace {

template <typename T>
T OrThrow(Result<T> result) {
  if (!result.ok()) throw SemnavError(result.error());
  return std::move(result).value();
}

// Ground truth at `stamp` by linear interpolation of a time-sorted TUM trajectory.
Pose2 GroundTruthAt(const std::vector<io::StampedPose3>& truth, Time stamp) {
  const auto after = std::lower_bound(truth.begin(), truth.end(), stamp,
                                      [](const io::StampedPose3& p, Time t) { return p.stamp < t; });
  if (after == truth.begin()) return truth.front().pose.ToPose2();
  if (after == truth.end()) return truth.back().pose.ToPose2();
  const auto before = after - 1;
  const double span = after->stamp - before->stamp;
  const double t = span > 0.0 ? (stamp - before->stamp) / span : 0.0;
  return Pose2::Interpolate(before->pose.ToPose2(), after->pose.ToPose2(), t);
}

TrajectoryErrors Score(const std::vector<Pose2>& estimate, const std::vector<Pose2>& truth) {
  TrajectoryErrors errors;
  double sum = 0.0, sum_sq = 0.0, sum_yaw = 0.0;
  for (std::size_t i = 0; i < estimate.size(); ++i) {
    const double e = (estimate[i].translation() - truth[i].translation()).norm();
    sum += e;
    sum_sq += e * e;
    sum_yaw += std::abs(WrapAngle(estimate[i].theta() - truth[i].theta()));
    errors.max_m = std::max(errors.max_m, e);
  }
  const double n = static_cast<double>(std::max<std::size_t>(estimate.size(), 1));
  errors.mean_m = sum / n;
  errors.rms_m = std::sqrt(sum_sq / n);
  errors.mean_yaw_deg = RadToDeg(sum_yaw / n);
  if (!estimate.empty()) errors.final_m = (estimate.back().translation() - truth.back().translation()).norm();
  return errors;
}

// SLAM pose at a camera frame: the scan pose before it carried forward by the odometry increment
// (the bridging rule of the relations metric), so camera frames between scans are not interpolated
// blindly.
Pose2 SlamPoseAt(const SlamStage& slam, Time stamp, const Pose2& odometry_at_stamp) {
  auto after = std::lower_bound(slam.stamps.begin(), slam.stamps.end(), stamp);
  std::size_t i = after == slam.stamps.begin() ? 0 : static_cast<std::size_t>(after - slam.stamps.begin()) - 1;
  i = std::min(i, slam.stamps.size() - 1);
  return slam.T_map_base[i] * slam.T_odom_base[i].between(odometry_at_stamp);
}

msg::DepthImage LoadDepth(const sim::DatasetCamera& camera, const sim::DatasetFrame& frame) {
  msg::DepthImage depth;
  depth.header.stamp = frame.stamp;
  depth.depth_m = OrThrow(sim::LoadDepthMetres(frame.depth, camera.depth_scale));
  return depth;
}

}  // namespace

SlamStage RunSlamStage(const sim::Dataset& dataset) {
  std::map<std::string, std::string> params;
  const std::vector<io::CarmenLaser> scans = io::LoadScans(dataset.carmen_log, {}, &params);
  slam::SlamConfig config;  // the default mode, as `semnav slam` runs it
  config.laser_forward_offset = io::FrontLaserOffset(params);
  const slam::SlamRunResult result = slam::RunSlam(scans, config, [](int done, int total) {
    spdlog::info("  slam: {}/{} scans", done, total);
  });
  SlamStage stage;
  stage.map = result.map;
  stage.integrated_scans = result.integrated_scans;
  stage.T_map_base = result.trajectory;
  const auto truth = OrThrow(io::ReadTumTrajectory(dataset.trajectory));
  SEMNAV_CHECK(!truth.empty() && !scans.empty(), "dataset without trajectory or scans");
  std::vector<Pose2> truth_at_scans;
  for (const auto& scan : scans) {
    stage.stamps.push_back(scan.scan.header.stamp);
    stage.T_odom_base.push_back(scan.odom_pose);
    truth_at_scans.push_back(GroundTruthAt(truth, scan.scan.header.stamp));
  }
  // The SLAM map frame is anchored where SLAM put the first scan; the ground truth's map frame is the
  // world's. One rigid transform (from the first pose, no fitting) relates them.
  stage.T_world_map = truth_at_scans.front() * stage.T_map_base.front().inverse();
  std::vector<Pose2> slam_in_world, odom_in_world;
  const Pose2 T_world_odom = truth_at_scans.front() * stage.T_odom_base.front().inverse();
  for (std::size_t i = 0; i < scans.size(); ++i) {
    slam_in_world.push_back(stage.T_world_map * stage.T_map_base[i]);
    odom_in_world.push_back(T_world_odom * stage.T_odom_base[i]);
  }
  stage.final_truth = truth_at_scans.back();
  stage.slam_errors = Score(slam_in_world, truth_at_scans);
  stage.odometry_errors = Score(odom_in_world, truth_at_scans);
  return stage;
}

MappingStage RunMappingStage(const sim::Dataset& dataset, const sim::World& world, const SlamStage& slam) {
  const sim::DatasetCamera* camera = dataset.camera("rgbd");
  if (camera == nullptr) {
    throw SemnavError(MakeError(ErrorCode::kNotFound, "dataset has no rgbd camera").WithFile(dataset.root.string()));
  }
  objects::MapBuilderOptions options;
  options.projection = objects::ProjectionMode::kRgbdLookup;
  objects::AlignVisibilityWithProjection(options);
  auto builder = OrThrow(objects::MapBuilder::Create(options));
  const projection::DepthLookupProjector plate_projector(options.depth_lookup);
  const msg::OccupancyGrid grid = slam.map.ToMessage();
  const PinholeCamera pinhole = OrThrow(PinholeCamera::Create(camera->intrinsics));
  std::vector<nav::DoorPlateReading> plate_readings;
  MappingStage stage;
  for (std::size_t f = 0; f < camera->frames.size(); ++f) {
    const sim::DatasetFrame& frame = camera->frames[f];
    ++stage.frames;
    const auto labelled = OrThrow(sim::LoadDetections(frame.detections));
    projection::CameraView view{pinhole, Pose3::FromPose2(SlamPoseAt(slam, frame.stamp, frame.odometry)),
                                camera->T_base_camera};
    // The fusion discounts evidence from frames taken while turning (motion blur): the robot's own
    // odometry says how fast it turned, as in build-map.
    view.angular_speed = OdometryAngularSpeed(camera->frames, f);
    std::vector<msg::Detection2D> detections;
    for (const auto& d : labelled) detections.push_back(d.detection);
    stage.detections += static_cast<int>(detections.size());
    if (detections.empty() || frame.depth.empty()) {
      builder->AddFrame(detections, view, nullptr, &grid);  // still counts as a view (misses)
      continue;
    }
    const msg::DepthImage depth = LoadDepth(*camera, frame);
    builder->AddFrame(detections, view, &depth, &grid);
    for (const auto& d : detections) {
      if (d.class_name != "door plate" || d.text.empty()) continue;
      if (auto observation = plate_projector.Project(d, depth, view)) {
        plate_readings.push_back({observation->position, d.text, view.T_world_camera().translation().head<2>()});
      }
    }
  }
  stage.objects = builder->Objects();
  stage.observations = builder->stats().observations;
  // The building's room-number table (seed 003), with each room's outline, in the SLAM map frame.
  const Pose2 T_map_world = slam.T_world_map.inverse();
  for (const sim::Room& room : world.rooms) {
    nav::RoomEntry entry{room.number, room.name, {}};
    for (const auto& p : room.polygon) entry.polygon.push_back(T_map_world * p);
    stage.rooms.rooms.push_back(std::move(entry));
  }
  const auto fused = OrThrow(nav::FuseDoorPlates(plate_readings, nav::RoomTable(stage.rooms.rooms), {}));
  stage.rooms.door_plates = fused.plates;
  stage.rejected_plates = fused.rejected;
  return stage;
}

std::vector<objects::MappedObject> GroundTruthInMapFrame(const sim::Dataset& dataset, const Pose2& T_world_map) {
  const Pose2 T_map_world = T_world_map.inverse();
  std::vector<objects::MappedObject> out;
  for (const auto& o : OrThrow(sim::LoadGroundTruthObjects(dataset.objects))) {
    objects::MappedObject m;
    m.id = std::to_string(o.id);
    m.class_name = o.class_name;
    const Eigen::Vector2d xy = T_map_world * Eigen::Vector2d(o.position.head<2>());
    m.position = Eigen::Vector3d(xy.x(), xy.y(), o.position.z());
    m.size = o.size;
    m.yaw = WrapAngle(o.yaw + T_map_world.theta());
    out.push_back(m);
  }
  return out;
}

DriveOutcome DrivePath(const DriveContext& context, const Pose2& true_start, const Pose2& estimated_start,
                       const nav::Path& path, std::uint64_t seed) {
  DriveOutcome outcome;
  outcome.final_truth = true_start;
  if (path.poses.empty()) return outcome;
  const sim::World& world = *context.world;
  std::vector<Eigen::Vector2d> route;
  for (const Pose2& p : path.poses) route.push_back(p.translation());
  sim::RouteFollower follower(world.robot, sim::FollowerOptions{}, route);
  const Pose2 T_base_laser = world.laser.T_base_laser.ToPose2();
  std::mt19937_64 rng(seed);
  Pose2 truth = true_start, estimate = estimated_start;
  sim::Twist twist;
  constexpr double kDt = 0.02;
  const int scan_every = std::max(1, static_cast<int>(std::lround(1.0 / (world.laser.rate * kDt))));
  constexpr int kClearanceBeams = 72;
  std::vector<double> ranges;
  outcome.min_clearance_m = std::numeric_limits<double>::infinity();
  const double time_limit = 30.0 + 4.0 * path.length_m / std::max(world.robot.max_linear_speed, 0.05);
  for (int step = 0; !follower.done() && outcome.seconds < time_limit; ++step) {
    twist = follower.Step(estimate, twist, kDt);
    truth = sim::IntegrateTwist(truth, twist, kDt);
    estimate = sim::IntegrateTwist(estimate, twist, kDt);  // dead reckoning between scans
    outcome.seconds += kDt;
    if (step % scan_every == 0) {
      // Localisation: the scan of the true world matched against the SLAM map, from the prediction.
      const msg::LaserScan scan = sim::SimulateLaserScan(*context.scene, world.laser, {}, truth, Time(), rng);
      const auto points = slam::ThinPoints(slam::ScanPoints(scan, world.laser.max_range), 0.05);
      const Pose2 predicted = estimate * T_base_laser;
      const slam::ScanMatchResult match = slam::RefineScanMatch(*context.field, points, predicted, predicted, {});
      if (match.score > 0.3) estimate = match.pose * T_base_laser.inverse();
    }
    if (step % 5 == 0) {
      // Clearance of the footprint centre at a low and a mid height (chairs, low boxes, table tops).
      for (double z : {0.1, 0.4}) {
        context.scene->CastScan(truth, z, -kPi, 2.0 * kPi / kClearanceBeams, kClearanceBeams, 5.0, ranges);
        for (double r : ranges) outcome.min_clearance_m = std::min(outcome.min_clearance_m, r);
      }
    }
  }
  outcome.final_truth = truth;
  outcome.final_distance_m = (estimate.translation() - route.back()).norm();
  outcome.localisation_error_m = ((context.T_world_map * estimate).translation() - truth.translation()).norm();
  outcome.arrived = follower.done() && outcome.final_distance_m <= 0.25;
  return outcome;
}

}  // namespace semnav::cli::demo
