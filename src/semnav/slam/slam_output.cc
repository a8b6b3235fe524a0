#include "semnav/slam/slam_output.h"

#include <opencv2/imgcodecs.hpp>

#include "semnav/core/atomic_file.h"
#include "semnav/io/tum_trajectory.h"

namespace semnav::slam {
namespace {

// map_saver colours: occupied black, free white, unknown grey; row 0 of the image = top (max y).
cv::Mat Preview(const msg::OccupancyGrid& grid) {
  cv::Mat image(static_cast<int>(grid.info.height), static_cast<int>(grid.info.width), CV_8UC1);
  for (std::uint32_t y = 0; y < grid.info.height; ++y) {
    auto* row = image.ptr<std::uint8_t>(static_cast<int>(grid.info.height - 1 - y));
    for (std::uint32_t x = 0; x < grid.info.width; ++x) {
      const std::int8_t v = grid.at(x, y);
      row[x] = v < 0 ? 205 : (v >= 65 ? 0 : 254);
    }
  }
  return image;
}

}  // namespace

Status WriteSlamOutputs(const std::vector<io::CarmenLaser>& scans, const SlamRunResult& result,
                        const std::filesystem::path& map_yaml, const std::filesystem::path& trajectory) {
  SEMNAV_CHECK(scans.size() == result.trajectory.size(), "one pose per scan");
  std::vector<io::StampedPose3> poses;
  poses.reserve(scans.size());
  for (std::size_t i = 0; i < scans.size(); ++i) {
    poses.push_back({scans[i].scan.header.stamp, Pose3::FromPose2(result.trajectory[i])});
  }
  const msg::OccupancyGrid grid = result.map.ToMessage();
  const cv::Mat preview = Preview(grid);
  std::filesystem::path png = map_yaml;
  png.replace_extension(".png");
  if (Status s = io::WriteTumTrajectory(trajectory, poses); !s.ok()) return s;
  return WriteFileAtomically(png, [&preview](const std::filesystem::path& tmp) -> Status {
    if (!cv::imwrite(tmp.string(), preview)) return MakeError(ErrorCode::kIoError, "cannot write PNG").WithFile(tmp.string());
    return Status::Ok();
  });
}

}  // namespace semnav::slam
