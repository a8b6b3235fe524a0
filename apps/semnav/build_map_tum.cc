// build-map on a TUM RGB-D folder: the detector runs on every rgb frame (a TUM folder carries no
// detections), poses from groundtruth.txt or a TUM trajectory file of the colour camera, the grid from
// the depth images as virtual scans (projection/depth_scan.h).

#include <fmt/format.h>

#include <opencv2/imgcodecs.hpp>

#include "build_map_sources.h"
#include "semnav/grid/scan_insertion.h"
#include "semnav/io/tum_rgbd_folder.h"
#include "semnav/io/tum_trajectory.h"
#include "semnav/perception/detector.h"
#include "semnav/projection/depth_scan.h"

namespace semnav::cli {

std::optional<Pose3> InterpolateTrajectory(const std::vector<io::StampedPose3>& poses, Time stamp, double max_gap) {
  const auto after = std::lower_bound(poses.begin(), poses.end(), stamp,
                                      [](const io::StampedPose3& p, Time t) { return p.stamp < t; });
  if (after == poses.end() || after == poses.begin()) return std::nullopt;
  const auto before = after - 1;
  if (stamp - before->stamp > max_gap || after->stamp - stamp > max_gap) return std::nullopt;
  const double span = after->stamp - before->stamp;
  return Pose3::Interpolate(before->pose, after->pose, span > 0.0 ? (stamp - before->stamp) / span : 0.0);
}

SourceResult RunTumSource(const BuildMapArgs& args, objects::MapBuilder& builder) {
  const io::TumRgbdFolder folder = OrThrowValue(io::ReadTumRgbdFolder(args.dataset));
  if (args.detections == "sim") {
    throw SemnavError(MakeError(ErrorCode::kInvalidArgument,
                                "a TUM RGB-D folder carries no detections: pass --detections <model card>")
                          .WithField("--detections"));
  }
  if (args.projection == "mono") {
    throw SemnavError(MakeError(ErrorCode::kUnsupported,
                                "a hand-held TUM camera has no known height above a floor plane: use rgbd or rgbd-cloud")
                          .WithField("--projection"));
  }
  std::vector<io::StampedPose3> trajectory;
  if (args.poses == "slam") {
    throw SemnavError(MakeError(ErrorCode::kUnsupported, "TUM RGB-D folders have no laser for SLAM: use "
                                                         "ground-truth or a trajectory file").WithField("--poses"));
  } else if (args.poses != "ground-truth") {
    trajectory = OrThrowValue(io::ReadTumTrajectory(args.poses));
    std::sort(trajectory.begin(), trajectory.end(), [](const auto& a, const auto& b) { return a.stamp < b.stamp; });
  }
  perception::DetectorOptions detector_options;
  detector_options.num_threads = args.threads;
  auto detector = OrThrowValue(perception::LoadDetector(args.detections, detector_options));
  const PinholeCamera camera = OrThrowValue(PinholeCamera::Create(folder.intrinsics));
  grid::OccupancyGrid grid{grid::OccupancyGridOptions{}};
  const projection::DepthScanOptions scan_options;
  std::size_t done = 0;
  for (const io::TumRgbdFrame& frame : folder.frames) {
    const std::optional<Pose3> pose =
        args.poses == "ground-truth" ? frame.T_world_camera : InterpolateTrajectory(trajectory, frame.stamp, 0.05);
    if (++done % 20 == 0) fmt::print(stderr, "build-map: frame {}/{}\n", done, folder.frames.size());
    if (!pose || (done - 1) % static_cast<std::size_t>(args.every) != 0) continue;
    const cv::Mat bgr = cv::imread(frame.rgb_path.string(), cv::IMREAD_COLOR);
    if (bgr.empty()) throw SemnavError(MakeError(ErrorCode::kIoError, "cannot read image").WithFile(frame.rgb_path.string()));
    msg::DepthImage depth;
    depth.depth_m = OrThrowValue(io::ReadTumDepth(frame.depth_path, folder.depth_scale));
    const perception::DetectionFrame detections = OrThrowValue(detector->Detect(bgr));
    // A hand-held camera: the "robot" is the camera itself.
    const projection::CameraView view{camera, *pose, Pose3::Identity()};
    const projection::DepthScan scan = projection::DepthToScan(depth, view, scan_options);
    grid.BeginUpdateBatch();
    grid::InsertScan(scan.scan, scan.T_map_laser, grid::ScanInsertionOptions{}, &grid);
    builder.AddFrame(detections.detections, view, &depth, nullptr);
  }
  return {grid.ToMessage()};
}

}  // namespace semnav::cli
