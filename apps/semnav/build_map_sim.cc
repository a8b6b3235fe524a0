// build-map on a simulator output (docs/DATASET.md): detections from the dataset's detection files
// (--detections sim) or a real detector on the rendered images (a model card), robot poses from the
// ground truth, from SLAM on the run's CARMEN log (--poses slam: slam::RunSlam's default mode, as
// `semnav slam` runs it; its grid becomes the bundle's), or a TUM trajectory of T_map_base_link, the
// camera mount from the dataset, and (ground truth, file) the occupancy grid from the CARMEN log's
// scans inserted at those poses (seed 000 eq. 5).

#include <fmt/format.h>

#include <map>
#include <string>

#include <opencv2/imgcodecs.hpp>

#include "build_map_sources.h"
#include "semnav/core/frames.h"
#include "semnav/grid/scan_insertion.h"
#include "semnav/io/carmen_log.h"
#include "semnav/io/tum_trajectory.h"
#include "semnav/perception/detector.h"
#include "semnav/sim/dataset.h"
#include "semnav/slam/slam_runner.h"

namespace semnav::cli {

std::optional<Pose3> InterpolateTrajectory(const std::vector<io::StampedPose3>& poses, Time stamp, double max_gap);

namespace {

std::vector<io::StampedPose3> ReadSortedTrajectory(const std::filesystem::path& path) {
  auto poses = OrThrowValue(io::ReadTumTrajectory(path));
  std::sort(poses.begin(), poses.end(), [](const auto& a, const auto& b) { return a.stamp < b.stamp; });
  return poses;
}

grid::OccupancyGrid BuildGrid(const sim::Dataset& dataset, const std::vector<io::StampedPose3>& trajectory) {
  std::map<std::string, std::string> params;
  const std::vector<io::CarmenLaser> scans = io::LoadScans(dataset.carmen_log, {}, &params);
  const Pose2 T_base_laser(io::FrontLaserOffset(params), 0.0, 0.0);
  grid::OccupancyGrid grid{grid::OccupancyGridOptions{}};
  for (const io::CarmenLaser& laser : scans) {
    const std::optional<Pose3> T_map_base = InterpolateTrajectory(trajectory, laser.scan.header.stamp, 0.5);
    if (!T_map_base) continue;
    grid::InsertScan(laser.scan, T_map_base->ToPose2() * T_base_laser, grid::ScanInsertionOptions{}, &grid);
  }
  return grid;
}

std::vector<msg::Detection2D> FrameDetections(const sim::DatasetFrame& frame, perception::Detector* detector) {
  std::vector<msg::Detection2D> detections;
  if (detector == nullptr) {
    for (auto& labelled : OrThrowValue(sim::LoadDetections(frame.detections))) {
      detections.push_back(std::move(labelled.detection));
    }
    return detections;
  }
  if (frame.rgb.empty()) {
    throw SemnavError(MakeError(ErrorCode::kFailedPrecondition, "the run has no images (--no-images): use "
                                                                "--detections sim").WithFile(frame.detections.string()));
  }
  const cv::Mat bgr = cv::imread(frame.rgb.string(), cv::IMREAD_COLOR);
  if (bgr.empty()) throw SemnavError(MakeError(ErrorCode::kIoError, "cannot read image").WithFile(frame.rgb.string()));
  return OrThrowValue(detector->Detect(bgr)).detections;
}

// SLAM poses at camera frames: the pose of the last scan at or before the frame, carried forward by
// the wheel odometry increment since that scan (camera and laser run at different rates).
struct SlamPoses {
  std::vector<Time> stamps;
  std::vector<Pose2> T_map_base;
  std::vector<Pose2> T_odom_base;
  grid::OccupancyGrid map{grid::OccupancyGridOptions{}};

  Pose2 At(Time stamp, const Pose2& odometry) const {
    const auto after = std::upper_bound(stamps.begin(), stamps.end(), stamp);
    const std::size_t i = after == stamps.begin() ? 0 : static_cast<std::size_t>(after - stamps.begin()) - 1;
    return T_map_base[i] * T_odom_base[i].between(odometry);
  }
};

SlamPoses RunSlamOnLog(const sim::Dataset& dataset) {
  std::map<std::string, std::string> params;
  const std::vector<io::CarmenLaser> scans = io::LoadScans(dataset.carmen_log, {}, &params);
  slam::SlamConfig config;  // the default mode, with the laser mounting the log names
  config.laser_forward_offset = io::FrontLaserOffset(params);
  slam::SlamRunResult result = slam::RunSlam(scans, config, [](int done, int total) {
    fmt::print(stderr, "build-map: slam {}/{} scans\n", done, total);
  });
  SlamPoses poses;
  for (const io::CarmenLaser& laser : scans) {
    poses.stamps.push_back(laser.scan.header.stamp);
    poses.T_odom_base.push_back(laser.odom_pose);
  }
  poses.T_map_base = std::move(result.trajectory);
  poses.map = std::move(result.map);
  return poses;
}

// The robot's pose at a frame from the source --poses names: the simulator's ground truth, the SLAM
// run, or a trajectory file (nullopt where the file does not cover the frame).
std::optional<Pose3> FramePose(const std::string& poses, const sim::DatasetFrame& frame,
                               const std::optional<SlamPoses>& slam_poses, const std::vector<io::StampedPose3>& trajectory) {
  if (poses == "ground-truth") return WorldFromRobot(frame.T_world_base);
  if (slam_poses) return WorldFromRobot(slam_poses->At(frame.stamp, frame.odometry));
  return InterpolateTrajectory(trajectory, frame.stamp, 0.5);
}

}  // namespace

double OdometryAngularSpeed(const std::vector<sim::DatasetFrame>& frames, std::size_t i) {
  const std::size_t a = i > 0 ? i - 1 : i;
  const std::size_t b = i + 1 < frames.size() ? i + 1 : i;
  return projection::AngularSpeed(Pose3::FromPose2(frames[a].odometry), Pose3::FromPose2(frames[b].odometry),
                                  frames[b].stamp - frames[a].stamp);
}

SourceResult RunSimSource(const BuildMapArgs& args, objects::MapBuilder& builder) {
  const sim::Dataset dataset = OrThrowValue(sim::LoadDataset(args.dataset));
  const bool mono = args.projection == "mono";
  const std::string camera_name = !args.camera.empty() ? args.camera : (mono ? "mono" : "rgbd");
  const sim::DatasetCamera* camera = dataset.camera(camera_name);
  if (camera == nullptr) {
    throw SemnavError(MakeError(ErrorCode::kNotFound, "the dataset has no camera '" + camera_name + "'")
                          .WithFile(args.dataset).WithField("--camera"));
  }
  if (!mono && !camera->has_depth) {
    throw SemnavError(MakeError(ErrorCode::kFailedPrecondition, "camera '" + camera_name + "' has no depth")
                          .WithField("--projection"));
  }
  const bool slam = args.poses == "slam";
  const std::vector<io::StampedPose3> trajectory =
      slam ? std::vector<io::StampedPose3>{}
           : ReadSortedTrajectory(args.poses == "ground-truth" ? dataset.trajectory : std::filesystem::path(args.poses));
  std::unique_ptr<perception::Detector> detector;
  if (args.detections != "sim") {
    perception::DetectorOptions options;
    options.num_threads = args.threads;
    detector = OrThrowValue(perception::LoadDetector(args.detections, options));
  }
  std::optional<SlamPoses> slam_poses;
  if (slam) slam_poses = RunSlamOnLog(dataset);
  SourceResult result;
  result.grid = slam ? slam_poses->map.ToMessage() : BuildGrid(dataset, trajectory).ToMessage();
  const msg::OccupancyGrid& grid_message = result.grid;
  const PinholeCamera pinhole = OrThrowValue(PinholeCamera::Create(camera->intrinsics));
  for (std::size_t f = 0; f < camera->frames.size(); ++f) {
    if (f % static_cast<std::size_t>(args.every) != 0) continue;
    const sim::DatasetFrame& frame = camera->frames[f];
    if ((f + 1) % 100 == 0) fmt::print(stderr, "build-map: frame {}/{}\n", f + 1, camera->frames.size());
    const std::optional<Pose3> T_world_base = FramePose(args.poses, frame, slam_poses, trajectory);
    if (!T_world_base) continue;
    std::vector<msg::Detection2D> detections = FrameDetections(frame, detector.get());
    msg::DepthImage depth;
    if (!mono) {
      if (frame.depth.empty() && detections.empty()) {
        // A light run (`semnav sim --light`, the demo's) writes depth only where there are
        // detections. Without depth the frame's expected-but-missed views cannot be told from
        // occluded ones, so it is skipped rather than fed as misses.
        ++result.frames_without_depth;
        continue;
      }
      if (frame.depth.empty()) {
        throw SemnavError(MakeError(ErrorCode::kFailedPrecondition, "the run has no depth images (--no-images)")
                              .WithFile(args.dataset).WithField("--projection"));
      }
      depth.depth_m = OrThrowValue(sim::LoadDepthMetres(frame.depth, camera->depth_scale));
    }
    projection::CameraView view{pinhole, *T_world_base, camera->T_base_camera};
    view.angular_speed = OdometryAngularSpeed(camera->frames, f);
    builder.AddFrame(detections, view, mono ? nullptr : &depth, &grid_message);
  }
  return result;
}

}  // namespace semnav::cli
