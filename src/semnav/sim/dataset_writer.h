#pragma once

// Writes a simulated run in the formats real data comes in (layout: docs/DATASET.md): a CARMEN log,
// TUM RGB-D style camera folders, per-frame detection JSON, ground truth, and dataset.json, the
// index that sim/dataset.h loads. Text outputs are collected in memory and written at Finish();
// images are written as they come. All files go through WriteFileAtomically.

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "semnav/core/error.h"
#include "semnav/io/carmen_writer.h"
#include "semnav/io/tum_trajectory.h"
#include "semnav/messages/laser_scan.h"
#include "semnav/sim/detector.h"
#include "semnav/sim/world.h"

namespace semnav::sim {

// One camera image with its poses and detections.
struct CameraFrame {
  Time stamp;
  const cv::Mat* bgr = nullptr;      // nullptr: no image written (--no-images)
  const cv::Mat* depth_m = nullptr;  // CV_32FC1 metres, RGB-D only
  Pose2 T_world_base;                // ground truth
  Pose2 odometry;                    // T_odom_base from the wheel odometry
  Pose3 T_world_camera;              // ground truth, optical frame
  double angular_speed = 0.0;
  std::vector<SimulatedDetection> detections;
};

class DatasetWriter {
 public:
  // `root` is where files go (a fresh folder); `world_yaml` is the world file's text, copied in.
  DatasetWriter(std::filesystem::path root, const World& world, std::string world_yaml);

  void AddParams(const std::vector<std::pair<std::string, std::string>>& params);
  void AddOdometry(Time stamp, const Pose2& odometry, double tv, double rv, std::int64_t left_ticks,
                   std::int64_t right_ticks, const Pose2& truth);
  // FLASER when the scan has FLASER geometry (180 degrees, ends included), else ROBOTLASER1.
  void AddScan(const msg::LaserScan& scan, const Pose2& odometry);
  // `camera` is "rgbd" or "mono"; `spec` its calibration.
  Status AddFrame(const std::string& camera, const CameraSpec& spec, const CameraFrame& frame);
  // Writes the text files, ground truth and dataset.json; `summary` goes into dataset.json.
  Status Finish(const nlohmann::json& summary);

 private:
  struct CameraText {
    CameraSpec spec;
    bool has_depth = false;
    std::string rgb, depth, associations;
    std::vector<io::StampedPose3> groundtruth;
    nlohmann::json frames = nlohmann::json::array();
  };
  Status WriteCameraFolder(const std::string& name, const CameraText& text) const;
  Status WriteGroundTruth() const;

  std::filesystem::path root_;
  const World* world_;
  std::string world_yaml_;
  io::CarmenWriter carmen_;
  std::vector<io::StampedPose3> trajectory_;
  std::vector<io::StampedPose3> odometry_;
  std::map<std::string, CameraText> cameras_;
  int scans_ = 0;
};

// TUM timestamps and file names: seconds with 6 decimals.
std::string StampText(Time stamp);

}  // namespace semnav::sim
