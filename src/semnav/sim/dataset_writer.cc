#include "semnav/sim/dataset_writer.h"

#include <fmt/format.h>

#include "semnav/core/atomic_file.h"
#include "semnav/io/png.h"
#include "semnav/sim/internal/ground_truth_files.h"

namespace semnav::sim {
namespace {

using nlohmann::json;

json PoseJson(const Pose2& p) { return json::array({p.x(), p.y(), p.theta()}); }

json Pose3Json(const Pose3& p) {
  const Eigen::Quaterniond& q = p.rotation();
  return json::array({p.translation().x(), p.translation().y(), p.translation().z(), q.x(), q.y(), q.z(), q.w()});
}

// TUM depth PNGs: 16-bit, 5000 units per metre, 0 = no depth.
cv::Mat TumDepth(const cv::Mat& depth_m) {
  cv::Mat out;
  depth_m.convertTo(out, CV_16UC1, 5000.0);
  return out;
}

json DetectionsJson(const std::string& image, Time stamp, const std::vector<SimulatedDetection>& detections) {
  json list = json::array();
  for (const SimulatedDetection& d : detections) {
    const msg::BoundingBox2D& b = d.detection.bbox;
    json entry = {{"class", d.detection.class_name},
                  {"class_id", d.detection.class_id},
                  {"score", std::round(d.detection.score * 1e4) / 1e4},
                  {"box", json::array({std::round(b.min_x() * 100) / 100, std::round(b.min_y() * 100) / 100,
                                       std::round(b.size_x * 100) / 100, std::round(b.size_y * 100) / 100})},
                  {"sim_source", DetectionSourceName(d.source)},
                  {"sim_object_id", d.object_id}};
    if (!d.detection.text.empty()) entry["text"] = d.detection.text;
    list.push_back(std::move(entry));
  }
  return {{"image", image}, {"stamp", stamp.seconds()}, {"detections", std::move(list)}};
}

}  // namespace

std::string StampText(Time stamp) {
  // Integer arithmetic: a double has only ~2e-7 s of resolution at Unix-epoch magnitudes.
  const std::int64_t us = (stamp.nanoseconds() + 500) / 1000;
  return fmt::format("{}.{:06d}", us / 1000000, us % 1000000);
}

DatasetWriter::DatasetWriter(std::filesystem::path root, const World& world, std::string world_yaml)
    : root_(std::move(root)), world_(&world), world_yaml_(std::move(world_yaml)), carmen_(root_ / "log.clf", "semnav-sim") {}

void DatasetWriter::AddParams(const std::vector<std::pair<std::string, std::string>>& params) {
  for (const auto& [name, value] : params) carmen_.WriteParam(name, value, Time());
}

void DatasetWriter::AddOdometry(Time stamp, const Pose2& odometry, double tv, double rv, std::int64_t left_ticks,
                                std::int64_t right_ticks, const Pose2& truth) {
  msg::WheelTicks ticks;
  ticks.header.stamp = stamp;
  ticks.left = left_ticks;
  ticks.right = right_ticks;
  carmen_.WriteTicks(ticks);
  msg::Odometry odom;
  odom.header.stamp = stamp;
  odom.header.frame_id = msg::kOdomFrame;
  odom.pose = odometry;
  odom.twist = {tv, rv};
  carmen_.WriteOdometry(odom);
  trajectory_.push_back({stamp, Pose3::FromPose2(truth)});
  odometry_.push_back({stamp, Pose3::FromPose2(odometry)});
}

void DatasetWriter::AddScan(const msg::LaserScan& scan, const Pose2& odometry) {
  // Raw-log convention: both FLASER pose triples are the odometry of the robot (not of the laser).
  if (!carmen_.WriteFlaser(scan, odometry, odometry).ok()) carmen_.WriteRobotLaser(scan, odometry, odometry);
  ++scans_;
}

Status DatasetWriter::AddFrame(const std::string& camera, const CameraSpec& spec, const CameraFrame& frame) {
  CameraText& text = cameras_[camera];
  text.spec = spec;
  const std::string stamp = StampText(frame.stamp);
  const std::string rgb_name = "rgb/" + stamp + ".png";
  const std::string depth_name = "depth/" + stamp + ".png";
  const bool has_depth = frame.depth_m != nullptr;
  if (frame.bgr) {
    if (Status s = io::WritePng(root_ / camera / rgb_name, *frame.bgr); !s.ok()) return s;
  }
  if (has_depth) {
    if (Status s = io::WritePng(root_ / camera / depth_name, TumDepth(*frame.depth_m)); !s.ok()) return s;
  }
  // A camera has depth when any frame wrote some (a light run writes depth only for some frames).
  text.has_depth = text.has_depth || has_depth;
  // The TUM lists name only files that exist.
  if (frame.bgr) text.rgb += stamp + " " + rgb_name + "\n";
  if (has_depth) text.depth += stamp + " " + depth_name + "\n";
  if (frame.bgr && has_depth) text.associations += stamp + " " + rgb_name + " " + stamp + " " + depth_name + "\n";
  text.groundtruth.push_back({frame.stamp, frame.T_world_camera});
  const std::string detections_name = "detections/" + camera + "/" + stamp + ".json";
  const json detections = DetectionsJson(camera + "/" + rgb_name, frame.stamp, frame.detections);
  if (Status s = WriteFileAtomically(root_ / detections_name, detections.dump() + "\n"); !s.ok()) return s;
  json entry = {{"stamp", frame.stamp.seconds()},
                {"stamp_ns", frame.stamp.nanoseconds()},
                {"rgb", frame.bgr ? json(camera + "/" + rgb_name) : json(nullptr)},
                {"depth", has_depth ? json(camera + "/" + depth_name) : json(nullptr)},
                {"detections", detections_name},
                {"T_world_base", PoseJson(frame.T_world_base)},
                {"odometry", PoseJson(frame.odometry)},
                {"T_world_camera", Pose3Json(frame.T_world_camera)},
                {"angular_speed", frame.angular_speed}};
  text.frames.push_back(std::move(entry));
  return Status::Ok();
}

Status DatasetWriter::WriteCameraFolder(const std::string& name, const CameraText& text) const {
  const std::filesystem::path folder = root_ / name;
  const std::string header = "# file: 'semnav sim', camera " + name + "\n# timestamp filename\n";
  std::vector<std::pair<std::string, std::string>> files = {
      {"rgb.txt", "# color images\n" + header + text.rgb},
      {"groundtruth.txt", "# ground truth trajectory of the camera optical frame in the map frame\n"
                          "# file: 'semnav sim'\n" + io::FormatTumTrajectory(text.groundtruth)},
      {"camera_info.yaml", internal::CameraInfoYaml(name, text.spec.intrinsics)},
      {"T_base_camera.yaml", internal::ExtrinsicsYaml(text.spec.T_base_camera)}};
  if (text.has_depth) {
    files.emplace_back("depth.txt", "# depth maps (16-bit PNG, 5000 = 1 m, 0 = no depth)\n" + header + text.depth);
    files.emplace_back("associations.txt", text.associations);
  }
  for (const auto& [file, content] : files) {
    if (Status s = WriteFileAtomically(folder / file, content); !s.ok()) return s;
  }
  return Status::Ok();
}

Status DatasetWriter::WriteGroundTruth() const {
  const std::filesystem::path gt = root_ / "ground_truth";
  for (const auto& [file, content] :
       std::vector<std::pair<std::string, std::string>>{
           {"objects.json", internal::ObjectsJson(*world_).dump(2) + "\n"},
           {"rooms.json", internal::RoomsJson(*world_).dump(2) + "\n"},
           {"trajectory.txt", "# ground truth T_map_base_link\n" + io::FormatTumTrajectory(trajectory_)},
           {"odometry.txt", "# wheel odometry T_odom_base_link (seed 000 eq. 1-4)\n" + io::FormatTumTrajectory(odometry_)}}) {
    if (Status s = WriteFileAtomically(gt / file, content); !s.ok()) return s;
  }
  return internal::WriteOccupancyMap(*world_, 0.05, gt / "map.yaml");
}

Status DatasetWriter::Finish(const json& summary) {
  if (Status s = WriteFileAtomically(root_ / "world.yaml", world_yaml_); !s.ok()) return s;
  if (Status s = carmen_.Close(); !s.ok()) return s;
  json index = {{"schema_version", 1},
                {"generator", "semnav sim"},
                {"world", "world.yaml"},
                {"carmen_log", "log.clf"},
                {"ground_truth", {{"objects", "ground_truth/objects.json"},
                                  {"rooms", "ground_truth/rooms.json"},
                                  {"trajectory", "ground_truth/trajectory.txt"},
                                  {"odometry", "ground_truth/odometry.txt"},
                                  {"map", "ground_truth/map.yaml"}}},
                {"summary", summary},
                {"cameras", json::object()}};
  for (const auto& [name, text] : cameras_) {
    if (Status s = WriteCameraFolder(name, text); !s.ok()) return s;
    const PinholeIntrinsics& k = text.spec.intrinsics;
    index["cameras"][name] = {{"folder", name},
                              {"has_depth", text.has_depth},
                              {"depth_scale", 5000.0},
                              {"width", k.width}, {"height", k.height},
                              {"fx", k.fx}, {"fy", k.fy}, {"cx", k.cx}, {"cy", k.cy},
                              {"T_base_camera", Pose3Json(text.spec.T_base_camera)},
                              {"frames", text.frames}};
  }
  if (Status s = WriteGroundTruth(); !s.ok()) return s;
  return WriteFileAtomically(root_ / "dataset.json", index.dump(1) + "\n");
}

}  // namespace semnav::sim
