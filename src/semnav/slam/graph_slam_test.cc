#include "semnav/slam/graph_slam.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <fstream>

#include "semnav/core/testing/shared_data.h"
#include "semnav/io/carmen_log.h"
#include "semnav/slam/internal/submap.h"
#include "semnav/slam/rbpf.h"
#include "semnav/slam/relations_metric.h"
#include "semnav/slam/slam_runner.h"

namespace semnav::slam {
namespace {

#ifdef SEMNAV_SANITIZED
constexpr std::size_t kSegmentScans = 500;
#else
constexpr std::size_t kSegmentScans = 2500;
#endif

struct Segment {
  std::vector<io::CarmenLaser> scans;
  std::vector<Relation> relations;  // those whose both ends are scans of the segment
};

Segment IntelSegment(const std::filesystem::path& shared) {
  Segment s;
  s.scans = io::LoadScans(shared / "datasets/laser/intel/intel.clf.gz");
  s.scans.resize(std::min(s.scans.size(), kSegmentScans));
  std::vector<double> stamps;
  for (const auto& scan : s.scans) stamps.push_back(scan.scan.header.stamp.seconds());
  std::sort(stamps.begin(), stamps.end());
  const auto has_scan = [&stamps](double t) {
    const auto it = std::lower_bound(stamps.begin(), stamps.end(), t - 1e-3);
    return it != stamps.end() && *it <= t + 1e-3;
  };
  for (const Relation& r : ReadRelations(shared / "datasets/laser/intel/intel.relations").ValueOrThrow()) {
    if (has_scan(r.t1) && has_scan(r.t2)) s.relations.push_back(r);
  }
  return s;
}

double MeanTranslationError(const Segment& s, const std::vector<Pose2>& poses) {
  std::vector<TimedPose> trajectory;
  for (std::size_t i = 0; i < s.scans.size(); ++i) trajectory.push_back({s.scans[i].scan.header.stamp.seconds(), poses[i]});
  return EvaluateRelations(trajectory, s.relations, {}).ValueOrThrow().translation.mean;
}

void ExpectBeatsOdometry(SlamMode mode, double max_error) {
  SEMNAV_REQUIRE_SHARED_DATA(shared);
  const Segment segment = IntelSegment(shared);
  // The benchmark's relations are sparse (~1 per 15 scans at the start of intel): demand enough of
  // them for the mean to mean something, scaled with the segment (34 fall inside 500 scans).
  ASSERT_GT(segment.relations.size(), kSegmentScans / 50);
  std::vector<Pose2> odometry;
  for (const auto& s : segment.scans) odometry.push_back(s.odom_pose);
  SlamConfig config;
  config.mode = mode;
  const SlamRunResult result = RunSlam(segment.scans, config);
  ASSERT_EQ(result.trajectory.size(), segment.scans.size());  // a pose for every scan
  const double slam_error = MeanTranslationError(segment, result.trajectory);
  const double odometry_error = MeanTranslationError(segment, odometry);
  ::testing::Test::RecordProperty("slam_error", std::to_string(slam_error));
#ifndef SEMNAV_SANITIZED
  // Over the first 500 scans (the sanitizer's segment) intel's odometry is still nearly exact
  // (0.018 m), so only the longer segment can show SLAM beating it; the bound below holds for both.
  EXPECT_LT(slam_error, odometry_error) << "odometry " << odometry_error;
#endif
  EXPECT_LT(slam_error, max_error) << "odometry " << odometry_error;
  const auto counts = result.map.CountStates();
  EXPECT_GT(counts.occupied, 1000u);
  EXPECT_GT(counts.free, 10000u);
}

TEST(GraphSlam, BeatsRawOdometryOnAnIntelSegment) { ExpectBeatsOdometry(SlamMode::kGraph, 0.05); }

// Measured on the 2500-scan segment: graph 0.017 m, rbpf 0.026 m (0.045 m before its proposal
// used the untempered covariance and motion draws, rbpf.h; 0.033 m before the scans between updates
// were blended, internal/update_blend.h).
TEST(Rbpf, BeatsRawOdometryOnAnIntelSegment) { ExpectBeatsOdometry(SlamMode::kRbpf, 0.04); }

TEST(SlamRunner, ALogWithoutScansIsAClearError) {
  try {
    RunSlam({}, SlamConfig{});
    FAIL() << "expected an error";
  } catch (const SemnavError& e) {
    EXPECT_NE(std::string(e.what()).find("no laser scans"), std::string::npos) << e.what();
  }
}

TEST(SlamRunner, StreamedLogWithoutScansIsAnErrorNamingTheFile) {
  semnav::testing::TemporaryDirectory dir;
  const auto log = dir.path() / "odom_only.clf";
  std::ofstream(log) << "PARAM robot_frontlaser_offset 0.0 nohost 0.0\n"
                        "ODOM 0.0 0.0 0.0 0.0 0.0 0.0 1.0 nohost 1.0\n";
  try {
    RunSlamOnLog(log, SlamConfig{});
    FAIL() << "expected an error";
  } catch (const SemnavError& e) {
    EXPECT_NE(std::string(e.what()).find(log.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("no laser scans"), std::string::npos) << e.what();
  }
}

// The CLI path: exit code 2, one `semnav: <file>: ...` line, and no output file written.
TEST(SlamCommand, ALogWithoutScansIsAClearErrorAndWritesNothing) {
  semnav::testing::TemporaryDirectory dir;
  const auto log = dir.path() / "odom_only.clf";
  std::ofstream(log) << "ODOM 0.0 0.0 0.0 0.0 0.0 0.0 1.0 nohost 1.0\n";
  const auto result = semnav::testing::RunCommand(
      fmt::format("'{}' slam '{}' --out '{}' --trajectory '{}'", semnav::testing::CliPath().string(), log.string(),
                  (dir.path() / "map.yaml").string(), (dir.path() / "traj.txt").string()));
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_EQ(result.output.rfind("semnav: " + log.string() + ": no laser scans", 0), 0u) << result.output;
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "map.yaml"));
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "traj.txt"));
}

// The tiled export (what `semnav slam` writes, lean for big logs) is the grid's export, cell for cell.
// A scan of one beam per angle in [first, last] (rad), every range `range` (m).
msg::LaserScan FanScan(double first, double last, int beams, float range) {
  msg::LaserScan scan;
  scan.angle_min = static_cast<float>(first);
  scan.angle_increment = beams > 1 ? static_cast<float>((last - first) / (beams - 1)) : 0.0f;
  scan.angle_max = static_cast<float>(last);
  scan.range_max = 20.0f;
  scan.ranges.assign(static_cast<std::size_t>(beams), range);
  return scan;
}

TEST(Submap, ActiveFieldWeightsKernelsByOccupancyProbability) {
  // From (0.025, 0.025), the centre of a 5 cm cell: an arc of radius 2 m hit by three scans, and one
  // cell straight up at 1.5 m (outside the arc's rays) hit once. The arc's cells have log-odds
  // 3 * 0.847, the single cell 0.847, so with the weighting their field peaks are 255 P =
  // 255 (1 - 1 / (1 + e^2.54)) = 236 and 255 * 0.7 = 178, the next cell up the beam 255 e^-0.5 P.
  for (const bool weighted : {true, false}) {
    internal::SubmapOptions options;
    options.field_by_occupancy = weighted;
    options.sub_cell_field = false;  // cell-centred kernels: the peaks are the cells' own values
    const Pose2 pose(0.025, 0.025, 0.0);
    internal::Submap submap(pose, options);
    for (int i = 0; i < 3; ++i) submap.Insert(FanScan(-0.3, 0.3, 61, 2.0f), pose);
    submap.Insert(FanScan(kPi / 2, kPi / 2, 1, 1.5f), pose);
    const LikelihoodField& field = submap.field();
    const auto value_at = [&field](double x, double y) {
      const Eigen::Vector2d c = (Eigen::Vector2d(x, y) - field.origin()) / field.resolution();
      return static_cast<int>(field.Cell(static_cast<int>(std::floor(c.x())), static_cast<int>(std::floor(c.y()))));
    };
    const double p3 = weighted ? 1.0 - 1.0 / (1.0 + std::exp(3.0 * 0.847)) : 1.0;
    const double p1 = weighted ? 1.0 - 1.0 / (1.0 + std::exp(0.847)) : 1.0;
    EXPECT_NEAR(value_at(2.025, 0.025), 255.0 * p3, 1.5) << "weighted " << weighted;
    EXPECT_NEAR(value_at(0.025, 1.525), 255.0 * p1, 1.5) << "weighted " << weighted;
    EXPECT_NEAR(value_at(0.025, 1.575), 255.0 * std::exp(-0.5) * p1, 1.5) << "weighted " << weighted;
  }
}

TEST(Submap, SubCellFieldCentresKernelsOnTheMeanHit) {
  // A straight wall at x = 2.012 m seen from (0.025, 0.025) by three identical scans of 41 beams
  // over +-0.2 rad: the wall cell of the robot's row, x in [2.00, 2.05), gets the hits of the beams
  // at 0 and +-0.01 rad, whose mean is (2.012, 0.025), 13 mm short of the cell centre. With sub-cell
  // kernels that cell and its row neighbours (centres 1.975 and 2.075) read 255 P exp(-d^2 / 2 sigma^2)
  // of their distances to the mean hit (13, 37 and 63 mm), P = 1 - 1 / (1 + e^(3 * 0.847)) in the
  // active field and 1 in the finished one; cell-centred kernels read distances 0, 50 and 50 mm.
  for (const bool sub_cell : {true, false}) {
    internal::SubmapOptions options;
    options.sub_cell_field = sub_cell;
    const Pose2 pose(0.025, 0.025, 0.0);
    internal::Submap submap(pose, options);
    msg::LaserScan scan = FanScan(-0.2, 0.2, 41, 1.0f);
    for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
      scan.ranges[i] = static_cast<float>((2.012 - 0.025) / std::cos(scan.BeamAngle(i)));
    }
    for (int i = 0; i < 3; ++i) submap.Insert(scan, pose);
    const double sigma = options.field.sigma;
    const auto expected = [&](double d, double p) { return 255.0 * p * std::exp(-0.5 * d * d / (sigma * sigma)); };
    const auto value_at = [&submap](double x, double y) {
      const LikelihoodField& field = submap.field();
      const Eigen::Vector2d c = (Eigen::Vector2d(x, y) - field.origin()) / field.resolution();
      return static_cast<int>(field.Cell(static_cast<int>(std::floor(c.x())), static_cast<int>(std::floor(c.y()))));
    };
    const std::vector<double> distances = sub_cell ? std::vector<double>{0.013, 0.037, 0.063}
                                                   : std::vector<double>{0.0, 0.05, 0.05};
    const double p3 = 1.0 - 1.0 / (1.0 + std::exp(3.0 * 0.847));
    for (const double p : {p3, 1.0}) {
      if (p == 1.0) submap.Finish();
      const std::string where =
          std::string(sub_cell ? "sub-cell" : "cell-centred") + (p == 1.0 ? ", finished" : ", active");
      EXPECT_NEAR(value_at(2.025, 0.025), expected(distances[0], p), 1.5) << where;
      EXPECT_NEAR(value_at(1.975, 0.025), expected(distances[1], p), 1.5) << where;
      EXPECT_NEAR(value_at(2.075, 0.025), expected(distances[2], p), 1.5) << where;
    }
  }
}

TEST(GraphSlam, TiledMapMessageEqualsTheGridsExport) {
  SEMNAV_REQUIRE_SHARED_DATA(shared);
  std::vector<io::CarmenLaser> scans = io::LoadScans(shared / "datasets/laser/intel/intel.clf.gz");
  scans.resize(300);
  GraphSlam slam(GraphSlamOptions{});
  for (const auto& s : scans) slam.AddScan(s.scan, s.odom_pose);
  slam.Finish();
  const msg::OccupancyGrid whole = slam.BuildMap().ToMessage();
  const msg::OccupancyGrid tiled = slam.BuildMapMessage(/*tile_cells=*/97);  // many tiles, ragged edges
  ASSERT_EQ(tiled.info.width, whole.info.width);
  ASSERT_EQ(tiled.info.height, whole.info.height);
  ASSERT_GT(whole.info.width, 3u * 97u);
  EXPECT_TRUE(tiled.info.origin.ToPose2().isApprox(whole.info.origin.ToPose2(), 1e-12));
  std::size_t differing = 0;
  for (std::size_t i = 0; i < whole.data.size(); ++i) differing += whole.data[i] != tiled.data[i] ? 1 : 0;
  EXPECT_EQ(differing, 0u);
}

TEST(Rbpf, IsDeterministicUnderASeed) {
  SEMNAV_REQUIRE_SHARED_DATA(shared);
  std::vector<io::CarmenLaser> scans = io::LoadScans(shared / "datasets/laser/intel/intel.clf.gz");
  scans.resize(300);
  SlamConfig config;
  config.mode = SlamMode::kRbpf;
  config.rbpf.particles = 8;
  const auto a = RunSlam(scans, config).trajectory;
  const auto b = RunSlam(scans, config).trajectory;
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_TRUE(a[i].isApprox(b[i], 0.0)) << i;
}

}  // namespace
}  // namespace semnav::slam
