#pragma once

// A TUM RGB-D benchmark folder (Sturm et al. 2012): rgb/ and depth/ PNGs, `associations.txt`
// (`rgb_stamp rgb_file depth_stamp depth_file`, or rgb.txt + depth.txt paired by nearest stamp
// within 20 ms), `groundtruth.txt` (TUM trajectory of the colour camera's optical centre,
// camera-to-world), depth PNGs 16-bit at `depth_scale` values per metre (TUM: 5000, 0 = no data).
// Intrinsics come from `camera.yaml` (fx, fy, cx, cy, width, height) when present, else from the
// TUM calibration of the sensor named in the folder name (fr1 / fr2 / fr3, TUM's published values).

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "semnav/core/error.h"
#include "semnav/core/pinhole_camera.h"
#include "semnav/core/pose3.h"
#include "semnav/core/time.h"
#include "semnav/messages/image.h"

namespace semnav::io {

struct TumRgbdFrame {
  Time stamp;                         // rgb stamp
  std::filesystem::path rgb_path;
  std::filesystem::path depth_path;
  std::optional<Pose3> T_world_camera;  // interpolated ground truth (optical frame); nullopt: none near
};

struct TumRgbdFolder {
  std::filesystem::path root;
  PinholeIntrinsics intrinsics;
  double depth_scale = 5000.0;
  std::vector<TumRgbdFrame> frames;
};

// True when `folder` looks like a TUM RGB-D folder (associations.txt or rgb.txt + depth.txt).
bool IsTumRgbdFolder(const std::filesystem::path& folder);

// Frames without a ground-truth pose within `max_pose_gap` seconds keep T_world_camera empty.
Result<TumRgbdFolder> ReadTumRgbdFolder(const std::filesystem::path& folder, double max_pose_gap = 0.02);

// A depth PNG as CV_32FC1 metres (0 = no data).
Result<cv::Mat> ReadTumDepth(const std::filesystem::path& path, double depth_scale);

}  // namespace semnav::io
