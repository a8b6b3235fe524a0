#include "semnav/io/tum_rgbd_folder.h"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <yaml-cpp/yaml.h>

#include "semnav/io/tum_trajectory.h"

namespace semnav::io {
namespace {

struct StampedFile {
  double stamp = 0.0;
  std::string file;
};

Result<std::vector<StampedFile>> ReadList(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) return MakeError(ErrorCode::kNotFound, "cannot open").WithFile(path.string());
  std::vector<StampedFile> out;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    StampedFile f;
    if (!(fields >> f.stamp >> f.file)) {
      return MakeError(ErrorCode::kParseError, "expected 'timestamp filename'")
          .WithFile(path.string())
          .WithLine(number);
    }
    out.push_back(f);
  }
  return out;
}

Result<std::vector<std::pair<StampedFile, StampedFile>>> ReadPairs(const std::filesystem::path& root) {
  std::vector<std::pair<StampedFile, StampedFile>> pairs;
  const auto associations = root / "associations.txt";
  if (std::filesystem::exists(associations)) {
    std::ifstream in(associations);
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
      if (line.empty() || line[0] == '#') continue;
      std::istringstream fields(line);
      StampedFile rgb, depth;
      if (!(fields >> rgb.stamp >> rgb.file >> depth.stamp >> depth.file)) {
        return MakeError(ErrorCode::kParseError, "expected 'rgb_stamp rgb_file depth_stamp depth_file'")
            .WithFile(associations.string())
            .WithLine(number);
      }
      pairs.emplace_back(rgb, depth);
    }
    return pairs;
  }
  auto rgb = ReadList(root / "rgb.txt");
  if (!rgb) return rgb.error();
  auto depth = ReadList(root / "depth.txt");
  if (!depth) return depth.error();
  // TUM's associate.py rule: nearest depth stamp within 20 ms.
  for (const StampedFile& r : *rgb) {
    const auto nearest = std::min_element(depth->begin(), depth->end(), [&](const auto& a, const auto& b) {
      return std::abs(a.stamp - r.stamp) < std::abs(b.stamp - r.stamp);
    });
    if (nearest != depth->end() && std::abs(nearest->stamp - r.stamp) < 0.02) pairs.emplace_back(r, *nearest);
  }
  return pairs;
}

Result<PinholeIntrinsics> ReadIntrinsics(const std::filesystem::path& root) {
  PinholeIntrinsics k;
  k.width = 640;
  k.height = 480;
  const auto yaml_path = root / "camera.yaml";
  if (std::filesystem::exists(yaml_path)) {
    try {
      const YAML::Node node = YAML::LoadFile(yaml_path.string());
      for (const auto& entry : node) {
        const std::string key = entry.first.as<std::string>();
        if (key == "fx") k.fx = entry.second.as<double>();
        else if (key == "fy") k.fy = entry.second.as<double>();
        else if (key == "cx") k.cx = entry.second.as<double>();
        else if (key == "cy") k.cy = entry.second.as<double>();
        else if (key == "width") k.width = entry.second.as<int>();
        else if (key == "height") k.height = entry.second.as<int>();
        else return MakeError(ErrorCode::kParseError, "unknown key").WithFile(yaml_path.string()).WithField(key);
      }
    } catch (const YAML::Exception& e) {
      return MakeError(ErrorCode::kParseError, e.what()).WithFile(yaml_path.string()).WithLine(e.mark.line + 1);
    }
    return k;
  }
  // TUM's published colour-camera calibrations (vision.in.tum.de, "file formats"), distortion left
  // out: the depth images are registered to the distorted colour image grid.
  const std::string name = root.filename().string();
  if (name.find("fr1") != std::string::npos || name.find("freiburg1") != std::string::npos) {
    k.fx = 517.3, k.fy = 516.5, k.cx = 318.6, k.cy = 255.3;
  } else if (name.find("fr2") != std::string::npos || name.find("freiburg2") != std::string::npos) {
    k.fx = 520.9, k.fy = 521.0, k.cx = 325.1, k.cy = 249.7;
  } else if (name.find("fr3") != std::string::npos || name.find("freiburg3") != std::string::npos) {
    k.fx = 535.4, k.fy = 539.2, k.cx = 320.1, k.cy = 247.6;
  } else {
    return MakeError(ErrorCode::kNotFound,
                     "no camera.yaml and the folder name names no TUM sensor (fr1/fr2/fr3): intrinsics unknown")
        .WithFile(root.string());
  }
  return k;
}

std::optional<Pose3> InterpolatePose(const std::vector<StampedPose3>& poses, Time stamp, double max_gap) {
  const auto after = std::lower_bound(poses.begin(), poses.end(), stamp,
                                      [](const StampedPose3& p, Time t) { return p.stamp < t; });
  if (after == poses.end() || after == poses.begin()) return std::nullopt;
  const auto before = after - 1;
  if (stamp - before->stamp > max_gap || after->stamp - stamp > max_gap) return std::nullopt;
  const double span = after->stamp - before->stamp;
  const double t = span > 0.0 ? (stamp - before->stamp) / span : 0.0;
  return Pose3::Interpolate(before->pose, after->pose, t);
}

}  // namespace

bool IsTumRgbdFolder(const std::filesystem::path& folder) {
  return std::filesystem::exists(folder / "associations.txt") ||
         (std::filesystem::exists(folder / "rgb.txt") && std::filesystem::exists(folder / "depth.txt"));
}

Result<TumRgbdFolder> ReadTumRgbdFolder(const std::filesystem::path& folder, double max_pose_gap) {
  TumRgbdFolder out;
  out.root = folder;
  auto intrinsics = ReadIntrinsics(folder);
  if (!intrinsics) return intrinsics.error();
  out.intrinsics = *intrinsics;
  auto pairs = ReadPairs(folder);
  if (!pairs) return pairs.error();
  std::vector<StampedPose3> poses;
  if (std::filesystem::exists(folder / "groundtruth.txt")) {
    auto read = ReadTumTrajectory(folder / "groundtruth.txt");
    if (!read) return read.error();
    poses = std::move(read).ValueOrThrow();
    std::sort(poses.begin(), poses.end(), [](const auto& a, const auto& b) { return a.stamp < b.stamp; });
  }
  for (const auto& [rgb, depth] : *pairs) {
    TumRgbdFrame frame;
    frame.stamp = Time::FromSeconds(rgb.stamp);
    frame.rgb_path = folder / rgb.file;
    frame.depth_path = folder / depth.file;
    frame.T_world_camera = InterpolatePose(poses, frame.stamp, max_pose_gap);
    out.frames.push_back(std::move(frame));
  }
  return out;
}

Result<cv::Mat> ReadTumDepth(const std::filesystem::path& path, double depth_scale) {
  const cv::Mat raw = cv::imread(path.string(), cv::IMREAD_ANYDEPTH);
  if (raw.empty()) return MakeError(ErrorCode::kIoError, "cannot read depth image").WithFile(path.string());
  if (raw.type() != CV_16UC1) {
    return MakeError(ErrorCode::kParseError, "expected a 16-bit single-channel depth PNG").WithFile(path.string());
  }
  cv::Mat depth;
  raw.convertTo(depth, CV_32FC1, 1.0 / depth_scale);
  return depth;
}

}  // namespace semnav::io
