#pragma once

// Reading a simulated dataset (docs/DATASET.md) back: dataset.json's frame index per camera (poses,
// image and detection files), the detections, depth images and the ground-truth objects. This is
// what build-map and the demo read; a real TUM RGB-D folder has no dataset.json and is read by io.

#include <Eigen/Core>
#include <filesystem>
#include <map>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "semnav/core/error.h"
#include "semnav/core/pinhole_camera.h"
#include "semnav/core/pose3.h"
#include "semnav/core/time.h"
#include "semnav/messages/image.h"

namespace semnav::sim {

struct DatasetFrame {
  Time stamp;
  std::filesystem::path rgb;         // absolute; empty when the run wrote no images
  std::filesystem::path depth;       // absolute; empty without depth or images
  std::filesystem::path detections;  // absolute path of the frame's detection JSON
  Pose2 T_world_base;                // ground truth (map frame)
  Pose2 odometry;                    // wheel odometry T_odom_base; odom = map at the first step
  Pose3 T_world_camera;              // ground truth of the optical frame
  double angular_speed = 0.0;        // rad/s at the frame (motion blur above ~0.4)
};

struct DatasetCamera {
  std::string name;                  // "rgbd" or "mono"
  bool has_depth = false;
  double depth_scale = 5000.0;       // depth PNG units per metre (TUM)
  PinholeIntrinsics intrinsics;
  Pose3 T_base_camera;               // T_base_link_camera_optical
  std::vector<DatasetFrame> frames;  // in time order
};

struct Dataset {
  std::filesystem::path root;
  std::filesystem::path world;        // world.yaml (sim::LoadWorld)
  std::filesystem::path carmen_log;   // log.clf (io::CarmenReader)
  std::filesystem::path objects;      // ground_truth/objects.json
  std::filesystem::path rooms;        // ground_truth/rooms.json
  std::filesystem::path trajectory;   // ground_truth/trajectory.txt (TUM, T_map_base_link)
  std::filesystem::path odometry;     // ground_truth/odometry.txt (TUM, T_odom_base_link)
  std::filesystem::path map;          // ground_truth/map.yaml (map_server)
  std::map<std::string, DatasetCamera> cameras;
  // nullptr when the dataset has no camera of that name.
  const DatasetCamera* camera(const std::string& name) const;
};

// Errors name the file and the field.
Result<Dataset> LoadDataset(const std::filesystem::path& root);

// A detection with the simulator's ground truth about it.
struct LabelledDetection {
  msg::Detection2D detection;
  std::string sim_source;  // "true", "confused", "contact_error", "background", "motion_blur", "door_plate", "misread_plate"
  int sim_object_id = -1;  // ground-truth object id (door index for plates), -1 for false positives
};
// One frame's detection JSON ({"image", "stamp", "detections": [{"class", "class_id", "score", "box",
// "text"?, "sim_source", "sim_object_id"}]}).
Result<std::vector<LabelledDetection>> LoadDetections(const std::filesystem::path& json_file);
// A TUM depth PNG as CV_32FC1 metres (0 = no depth).
Result<cv::Mat> LoadDepthMetres(const std::filesystem::path& png, double depth_scale = 5000.0);

struct GroundTruthObject {
  int id = 0;
  std::string class_name;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // box centre, map frame
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  double yaw = 0.0;
  std::string room;  // room number, "" outside rooms
};
// ground_truth/objects.json (schema_version 1).
Result<std::vector<GroundTruthObject>> LoadGroundTruthObjects(const std::filesystem::path& json_file);

}  // namespace semnav::sim
