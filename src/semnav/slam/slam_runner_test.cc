#include "semnav/slam/slam_runner.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "semnav/core/testing/shared_data.h"
#include "semnav/io/carmen_log.h"
#include "semnav/io/carmen_writer.h"

namespace semnav::slam {
namespace {

#ifdef SEMNAV_SANITIZED
constexpr std::size_t kScans = 300;
#else
constexpr std::size_t kScans = 1000;
#endif

// The intel scans as if the laser sat `offset` metres ahead of base_link: the scans stay where they
// were taken, base_link is moved back, T_odom_base_link = T_odom_laser * T_laser_base_link.
std::vector<io::CarmenLaser> WithLaserAhead(std::vector<io::CarmenLaser> scans, double offset) {
  const Pose2 T_laser_base_link(-offset, 0.0, 0.0);
  for (io::CarmenLaser& s : scans) {
    s.odom_pose = s.odom_pose * T_laser_base_link;
    s.laser_pose = s.odom_pose;
  }
  return scans;
}

std::filesystem::path WriteLog(const std::vector<io::CarmenLaser>& scans, const std::string& offset,
                               const std::filesystem::path& path) {
  io::CarmenWriter writer(path);
  if (!offset.empty()) writer.WriteParam("robot_frontlaser_offset", offset, scans.front().scan.header.stamp);
  for (const io::CarmenLaser& s : scans) EXPECT_TRUE(writer.WriteFlaser(s.scan, s.odom_pose, s.laser_pose).ok());
  EXPECT_TRUE(writer.Close().ok());
  return path;
}

double MeanDistance(const std::vector<Pose2>& a, const std::vector<Pose2>& b) {
  EXPECT_EQ(a.size(), b.size());
  double sum = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) sum += (a[i].translation() - b[i].translation()).norm();
  return sum / static_cast<double>(a.size());
}

std::vector<Pose2> LaserPoses(const std::vector<Pose2>& T_map_base_link, double offset) {
  std::vector<Pose2> T_map_laser;
  for (const Pose2& pose : T_map_base_link) T_map_laser.push_back(pose * Pose2(offset, 0.0, 0.0));
  return T_map_laser;
}

// A laser mounted ahead of the wheel axis: SLAM must track the laser with the laser's odometry and
// report base_link. Same scans, same laser motion as the unshifted log, so the laser poses must agree
// with the unshifted run; ignoring the mounting shifts them by the offset (0.3 m here).
TEST(SlamRunnerLaserMount, ALaserAheadOfBaseLinkGivesTheBaseLinkTrajectory) {
  SEMNAV_REQUIRE_SHARED_DATA(shared);
  std::vector<io::CarmenLaser> scans = io::LoadScans(shared / "datasets/laser/intel/intel.clf.gz");
  scans.resize(std::min(scans.size(), kScans));
  const SlamRunResult reference = RunSlam(scans, SlamConfig{});

  constexpr double kOffset = 0.3;
  const std::vector<io::CarmenLaser> shifted = WithLaserAhead(scans, kOffset);
  SlamConfig config;
  config.laser_forward_offset = kOffset;
  const SlamRunResult result = RunSlam(shifted, config);
  EXPECT_LT(MeanDistance(LaserPoses(result.trajectory, kOffset), reference.trajectory), 0.02);
  // The trajectory is of base_link: the offset behind the laser, along the robot's heading.
  EXPECT_NEAR(MeanDistance(result.trajectory, reference.trajectory), kOffset, 0.02);

  // The same through a log file: the offset comes from its PARAM robot_frontlaser_offset. The file
  // holds the shifted poses rounded to 6 decimals, and SLAM amplifies that rounding into a global drift
  // of a few cm over a thousand scans (chaos, not error): compare the first 200 scans (2-4 mm apart;
  // 0.3 m if the PARAM were ignored).
  const semnav::testing::TemporaryDirectory dir;
  const SlamRunResult from_log = RunSlamOnLog(WriteLog(shifted, "0.3", dir.path() / "ahead.clf"), SlamConfig{});
  const auto first = [](std::vector<Pose2> poses) { return std::vector<Pose2>(poses.begin(), poses.begin() + 200); };
  EXPECT_LT(MeanDistance(first(LaserPoses(from_log.trajectory, kOffset)), first(reference.trajectory)), 0.01);
}

TEST(SlamRunnerLaserMount, ANonFiniteLaserOffsetIsRejectedByName) {
  SlamConfig config;
  config.laser_forward_offset = std::numeric_limits<double>::quiet_NaN();
  const Status status = config.Validate();
  ASSERT_FALSE(status.ok());
  EXPECT_EQ(status.error().field, "laser_forward_offset");
}

}  // namespace
}  // namespace semnav::slam
