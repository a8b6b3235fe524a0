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
  // The message built tile by tile (MapOutput::kMessage) when there is one; the grid's export otherwise.
  msg::OccupancyGrid exported;
  if (result.map_message.data.empty()) exported = result.map.ToMessage();
  const msg::OccupancyGrid& grid = result.map_message.data.empty() ? exported : result.map_message;
  std::filesystem::path png = map_yaml;
  png.replace_extension(".png");
  if (Status s = io::WriteTumTrajectory(trajectory, poses); !s.ok()) return s;
  if (Status s = io::WriteMapServerMap(map_yaml, grid); !s.ok()) return s;
  // After the PGM, so its image and encoding buffer are freed before the preview's are made.
  return io::WritePng(png, io::MapSaverImage(grid));
}

}  // namespace semnav::slam
