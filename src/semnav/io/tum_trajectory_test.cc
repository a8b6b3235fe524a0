#include "semnav/io/tum_trajectory.h"

#include <gtest/gtest.h>

#include <fstream>

#include "semnav/core/testing/shared_data.h"

namespace semnav::io {
namespace {

TEST(TumTrajectory, FormatsMicrosecondsOfLargeEpochsExactly) {
  const std::vector<StampedPose3> poses = {
      {Time::FromNanoseconds(976052905167303000LL), Pose3::FromPose2(Pose2(1.5, -2.25, kPi / 2))}};
  const std::string text = FormatTumTrajectory(poses);
  EXPECT_NE(text.find("976052905.167303 1.500000 -2.250000 0.000000 0.000000000 0.000000000 0.707106781 0.707106781"),
            std::string::npos)
      << text;
}

TEST(TumTrajectory, RoundTripsAndNamesABadLine) {
  testing::TemporaryDirectory dir;
  const auto path = dir.path() / "traj.txt";
  const std::vector<StampedPose3> poses = {{Time::FromSeconds(1.0), Pose3::FromPose2(Pose2(0.1, 0.2, 0.3))},
                                           {Time::FromSeconds(0.5), Pose3::FromPose2(Pose2(-1, 2, -3))}};
  ASSERT_TRUE(WriteTumTrajectory(path, poses).ok());
  auto read = ReadTumTrajectory(path);
  ASSERT_TRUE(read.ok()) << read.error().ToString();
  ASSERT_EQ(read->size(), 2u);
  EXPECT_EQ((*read)[1].stamp, Time::FromSeconds(0.5));  // file order kept
  EXPECT_TRUE((*read)[0].pose.ToPose2().isApprox(Pose2(0.1, 0.2, 0.3), 1e-6));
  std::ofstream(path, std::ios::app) << "2.0 1 2 3\n";
  auto bad = ReadTumTrajectory(path);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().line, 4);
}

}  // namespace
}  // namespace semnav::io
