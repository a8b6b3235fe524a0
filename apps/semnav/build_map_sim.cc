// build-map on a simulator output (docs/DATASET.md): detections from the dataset's detection files
// (--detections sim) or a real detector on the rendered images (a model card), robot poses from the
// ground truth or a TUM trajectory of T_map_base_link, the camera mount from the dataset, and the
// occupancy grid from the CARMEN log's scans inserted at those poses (seed 000 eq. 5).

#include <fmt/format.h>

#include <opencv2/imgcodecs.hpp>

#include "build_map_sources.h"
#include "semnav/core/frames.h"
#include "semnav/grid/scan_insertion.h"
#include "semnav/io/carmen_log.h"
#include "semnav/io/tum_trajectory.h"
#include "semnav/perception/detector.h"
#include "semnav/sim/dataset.h"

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

}  // namespace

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
  if (args.poses == "slam") {
    throw SemnavError(MakeError(ErrorCode::kUnsupported, "--poses slam: no SLAM pose source is available yet; "
                                                         "run SLAM and pass its trajectory file").WithField("--poses"));
  }
  const std::vector<io::StampedPose3> trajectory =
      ReadSortedTrajectory(args.poses == "ground-truth" ? dataset.trajectory : std::filesystem::path(args.poses));
  std::unique_ptr<perception::Detector> detector;
  if (args.detections != "sim") {
    perception::DetectorOptions options;
    options.num_threads = args.threads;
    detector = OrThrowValue(perception::LoadDetector(args.detections, options));
  }
  const grid::OccupancyGrid grid = BuildGrid(dataset, trajectory);
  const msg::OccupancyGrid grid_message = grid.ToMessage();
  const PinholeCamera pinhole = OrThrowValue(PinholeCamera::Create(camera->intrinsics));
  std::size_t done = 0;
  for (const sim::DatasetFrame& frame : camera->frames) {
    if (++done % 100 == 0) fmt::print(stderr, "build-map: frame {}/{}\n", done, camera->frames.size());
    const std::optional<Pose3> T_world_base =
        args.poses == "ground-truth" ? std::optional<Pose3>(WorldFromRobot(frame.T_world_base))
                                     : InterpolateTrajectory(trajectory, frame.stamp, 0.5);
    if (!T_world_base) continue;
    msg::DepthImage depth;
    if (!mono) {
      if (frame.depth.empty()) {
        throw SemnavError(MakeError(ErrorCode::kFailedPrecondition, "the run has no depth images (--no-images)")
                              .WithFile(args.dataset).WithField("--projection"));
      }
      depth.depth_m = OrThrowValue(sim::LoadDepthMetres(frame.depth, camera->depth_scale));
    }
    const projection::CameraView view{pinhole, *T_world_base, camera->T_base_camera};
    builder.AddFrame(FrameDetections(frame, detector.get()), view, mono ? nullptr : &depth, &grid_message);
  }
  return {grid_message};
}

}  // namespace semnav::cli
