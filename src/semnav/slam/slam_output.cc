#include "semnav/slam/slam_output.h"

#include "semnav/io/map_server.h"
#include "semnav/io/png.h"
#include "semnav/io/tum_trajectory.h"

namespace semnav::slam {

Status WriteSlamOutputs(const SlamRunResult& result, const std::filesystem::path& map_yaml,
                        const std::filesystem::path& trajectory) {
  SEMNAV_CHECK(result.stamps.size() == result.trajectory.size(), "one pose per scan");
  std::vector<io::StampedPose3> poses;
  poses.reserve(result.stamps.size());
  for (std::size_t i = 0; i < result.stamps.size(); ++i) {
    poses.push_back({result.stamps[i], Pose3::FromPose2(result.trajectory[i])});
  }
  const msg::OccupancyGrid grid = result.map.ToMessage();
  const cv::Mat preview = io::MapSaverImage(grid);
  std::filesystem::path png = map_yaml;
  png.replace_extension(".png");
  if (Status s = io::WriteTumTrajectory(trajectory, poses); !s.ok()) return s;
  if (Status s = io::WriteMapServerMap(map_yaml, grid); !s.ok()) return s;
  return io::WritePng(png, preview);
}

}  // namespace semnav::slam
