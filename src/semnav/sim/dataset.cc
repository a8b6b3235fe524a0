#include "semnav/sim/dataset.h"

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "semnav/core/atomic_file.h"

namespace semnav::sim {
namespace {

using nlohmann::json;

Result<json> ReadJson(const std::filesystem::path& path) {
  Result<std::string> text = ReadFile(path);
  if (!text.ok()) return text.error();
  try {
    return json::parse(*text);
  } catch (const json::exception& e) {
    return MakeError(ErrorCode::kParseError, e.what()).WithFile(path.string());
  }
}

Pose2 Pose2FromJson(const json& j) { return Pose2(j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>()); }

Pose3 Pose3FromJson(const json& j) {
  const Eigen::Quaterniond q(j.at(6).get<double>(), j.at(3).get<double>(), j.at(4).get<double>(), j.at(5).get<double>());
  return Pose3(q, Eigen::Vector3d(j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>()));
}

std::filesystem::path OptionalPath(const std::filesystem::path& root, const json& j) {
  return j.is_null() ? std::filesystem::path() : root / j.get<std::string>();
}

// Parses one camera entry; `field` names it in errors (thrown as json exceptions, caught by the caller).
DatasetCamera CameraFromJson(const std::filesystem::path& root, const std::string& name, const json& j) {
  DatasetCamera camera;
  camera.name = name;
  camera.has_depth = j.at("has_depth").get<bool>();
  camera.depth_scale = j.at("depth_scale").get<double>();
  camera.intrinsics.width = j.at("width").get<int>();
  camera.intrinsics.height = j.at("height").get<int>();
  camera.intrinsics.fx = j.at("fx").get<double>();
  camera.intrinsics.fy = j.at("fy").get<double>();
  camera.intrinsics.cx = j.at("cx").get<double>();
  camera.intrinsics.cy = j.at("cy").get<double>();
  camera.T_base_camera = Pose3FromJson(j.at("T_base_camera"));
  for (const json& f : j.at("frames")) {
    DatasetFrame frame;
    // stamp_ns is exact; seconds in a double are ~0.2 us coarse at Unix-epoch magnitudes.
    frame.stamp = f.contains("stamp_ns") ? Time::FromNanoseconds(f.at("stamp_ns").get<std::int64_t>())
                                         : Time::FromSeconds(f.at("stamp").get<double>());
    frame.rgb = OptionalPath(root, f.at("rgb"));
    frame.depth = OptionalPath(root, f.at("depth"));
    frame.detections = root / f.at("detections").get<std::string>();
    frame.T_world_base = Pose2FromJson(f.at("T_world_base"));
    frame.odometry = Pose2FromJson(f.at("odometry"));
    frame.T_world_camera = Pose3FromJson(f.at("T_world_camera"));
    frame.angular_speed = f.at("angular_speed").get<double>();
    camera.frames.push_back(std::move(frame));
  }
  return camera;
}

}  // namespace

const DatasetCamera* Dataset::camera(const std::string& name) const {
  const auto it = cameras.find(name);
  return it == cameras.end() ? nullptr : &it->second;
}

Result<Dataset> LoadDataset(const std::filesystem::path& root) {
  const std::filesystem::path index_path = root / "dataset.json";
  Result<json> index = ReadJson(index_path);
  if (!index.ok()) return index.error();
  Dataset dataset;
  dataset.root = root;
  try {
    if (index->at("schema_version").get<int>() != 1) {
      return MakeError(ErrorCode::kUnsupported, "unknown schema_version").WithFile(index_path.string()).WithField("schema_version");
    }
    dataset.world = root / index->at("world").get<std::string>();
    dataset.carmen_log = root / index->at("carmen_log").get<std::string>();
    const json& gt = index->at("ground_truth");
    dataset.objects = root / gt.at("objects").get<std::string>();
    dataset.rooms = root / gt.at("rooms").get<std::string>();
    dataset.trajectory = root / gt.at("trajectory").get<std::string>();
    dataset.odometry = root / gt.at("odometry").get<std::string>();
    dataset.map = root / gt.at("map").get<std::string>();
    for (const auto& [name, camera] : index->at("cameras").items()) {
      dataset.cameras[name] = CameraFromJson(root, name, camera);
    }
  } catch (const json::exception& e) {
    return MakeError(ErrorCode::kParseError, e.what()).WithFile(index_path.string());
  }
  return dataset;
}

Result<std::vector<LabelledDetection>> LoadDetections(const std::filesystem::path& json_file) {
  Result<json> j = ReadJson(json_file);
  if (!j.ok()) return j.error();
  std::vector<LabelledDetection> out;
  try {
    const Time stamp = Time::FromSeconds(j->value("stamp", 0.0));
    for (const json& d : j->at("detections")) {
      LabelledDetection labelled;
      msg::Detection2D& det = labelled.detection;
      det.header.stamp = stamp;
      det.header.frame_id = "camera_optical";
      det.class_name = d.at("class").get<std::string>();
      det.class_id = d.at("class_id").get<int>();
      det.score = d.at("score").get<double>();
      const json& box = d.at("box");
      det.bbox = msg::BoundingBox2D::FromXywh(box.at(0).get<double>(), box.at(1).get<double>(), box.at(2).get<double>(),
                                              box.at(3).get<double>());
      det.text = d.value("text", std::string());
      labelled.sim_source = d.value("sim_source", std::string());
      labelled.sim_object_id = d.value("sim_object_id", -1);
      out.push_back(std::move(labelled));
    }
  } catch (const json::exception& e) {
    return MakeError(ErrorCode::kParseError, e.what()).WithFile(json_file.string()).WithField("detections");
  }
  return out;
}

Result<cv::Mat> LoadDepthMetres(const std::filesystem::path& png, double depth_scale) {
  const cv::Mat raw = cv::imread(png.string(), cv::IMREAD_ANYDEPTH);
  if (raw.empty() || raw.type() != CV_16UC1) {
    return MakeError(ErrorCode::kParseError, "not a 16-bit depth PNG").WithFile(png.string());
  }
  cv::Mat metres;
  raw.convertTo(metres, CV_32FC1, 1.0 / depth_scale);
  return metres;
}

Result<std::vector<GroundTruthObject>> LoadGroundTruthObjects(const std::filesystem::path& json_file) {
  Result<json> j = ReadJson(json_file);
  if (!j.ok()) return j.error();
  std::vector<GroundTruthObject> out;
  try {
    for (const json& o : j->at("objects")) {
      GroundTruthObject object;
      object.id = o.at("id").get<int>();
      object.class_name = o.at("class").get<std::string>();
      const json& p = o.at("position");
      const json& s = o.at("size");
      object.position = {p.at(0).get<double>(), p.at(1).get<double>(), p.at(2).get<double>()};
      object.size = {s.at(0).get<double>(), s.at(1).get<double>(), s.at(2).get<double>()};
      object.yaw = o.at("yaw").get<double>();
      object.room = o.contains("room") && o.at("room").is_string() ? o.at("room").get<std::string>() : "";
      out.push_back(std::move(object));
    }
  } catch (const json::exception& e) {
    return MakeError(ErrorCode::kParseError, e.what()).WithFile(json_file.string()).WithField("objects");
  }
  return out;
}

}  // namespace semnav::sim
