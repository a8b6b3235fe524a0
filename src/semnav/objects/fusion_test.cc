// Fusion backends against simulated observation streams with known truth.

#include "semnav/objects/fusion.h"

#include <gtest/gtest.h>

#include <random>

#include "semnav/core/frames.h"
#include "semnav/objects/evaluation.h"

namespace semnav::objects {
namespace {

projection::CameraView ViewAt(double x, double y, double yaw) {
  PinholeIntrinsics k;
  k.width = 640;
  k.height = 480;
  k.fx = k.fy = 525.0;
  k.cx = 319.5;
  k.cy = 239.5;
  return {PinholeCamera::Create(k).value(), WorldFromRobot(Pose2(x, y, yaw)),
          CameraMountFromTilt({0.0, 0.0, 0.6}, 0.3)};
}

projection::ObjectObservation Observe(const std::string& name, const Eigen::Vector3d& p, double sigma) {
  projection::ObjectObservation z;
  z.class_name = name;
  z.score = 0.8;
  z.position = p;
  z.covariance = sigma * sigma * Eigen::Matrix3d::Identity();
  return z;
}

std::unique_ptr<FusionBackend> Make(const std::string& name) {
  auto backend = CreateFusionBackend(name, FusionOptions{});
  EXPECT_TRUE(backend.ok());
  return std::move(backend).ValueOrThrow();
}

// Two chairs 0.45 m apart, seen in every frame with 5 cm jitter from a camera moving past them.
std::vector<FusionFrame> TwoChairs(std::mt19937& rng, const std::vector<Eigen::Vector3d>& truth, int frames) {
  std::normal_distribution<double> jitter(0.0, 0.05);
  std::vector<FusionFrame> out;
  for (int f = 0; f < frames; ++f) {
    FusionFrame frame{ViewAt(0.0, -0.5 + 0.05 * f, 0.0), {}, nullptr, nullptr};
    for (const Eigen::Vector3d& p : truth) {
      frame.observations.push_back(Observe("chair", p + Eigen::Vector3d(jitter(rng), jitter(rng), 0.0), 0.07));
    }
    out.push_back(std::move(frame));
  }
  return out;
}

TEST(SemnavFusion, KeepsTwoCloseSameClassObjectsApart) {
  std::mt19937 rng(3);
  const std::vector<Eigen::Vector3d> truth = {{3.0, 0.0, 0.0}, {3.0, 0.45, 0.0}};
  auto fusion = Make("semnav");
  for (const FusionFrame& frame : TwoChairs(rng, truth, 20)) fusion->AddFrame(frame);
  const auto objects = fusion->Objects();
  ASSERT_EQ(objects.size(), 2u);
  std::vector<MappedObject> gt;
  for (const auto& p : truth) gt.push_back({"gt", "chair", p, {}, 0.0, 1.0, 0});
  const Evaluation e = EvaluateObjectMap(objects, gt, EvaluationOptions{0.15});
  EXPECT_EQ(e.overall.true_positives, 2);
  EXPECT_LT(e.median_error, 0.05);
  for (const auto& o : objects) EXPECT_EQ(o.observations, 20);
}

TEST(SemnavFusion, MergesAJitteredClusterIntoOne) {
  // One bottle, detected twice in some frames (duplicate boxes), 12 cm jitter: seed 002's FP cluster.
  std::mt19937 rng(11);
  std::normal_distribution<double> jitter(0.0, 0.12);
  const Eigen::Vector3d truth(2.5, 1.0, 0.0);
  auto semnav = Make("semnav");
  auto naive = Make("naive");
  for (int f = 0; f < 40; ++f) {
    FusionFrame frame{ViewAt(0.0, 0.0, 0.35), {}, nullptr, nullptr};
    const int copies = f % 3 == 0 ? 2 : 1;
    for (int c = 0; c < copies; ++c) {
      frame.observations.push_back(Observe("bottle", truth + Eigen::Vector3d(jitter(rng), jitter(rng), 0.0), 0.12));
    }
    semnav->AddFrame(frame);
    naive->AddFrame(frame);
  }
  const auto objects = semnav->Objects();
  ASSERT_EQ(objects.size(), 1u);
  EXPECT_LT((objects[0].position - truth).head<2>().norm(), 0.08);
  EXPECT_EQ(objects[0].observations, 40 + 14);
  // The 15 cm rule plots a cluster around it (the paper's failure).
  EXPECT_GT(naive->Objects().size(), 4u);
}

TEST(SemnavFusion, UnconfirmedFalsePositiveIsNeverReportedAndDies) {
  auto fusion = Make("semnav");
  const projection::CameraView view = ViewAt(0.0, 0.0, 0.0);
  fusion->AddFrame({view, {Observe("cup", {2.0, 0.2, 0.0}, 0.05), Observe("tv", {3.0, -0.3, 0.0}, 0.05)}, nullptr, nullptr});
  for (int f = 0; f < 5; ++f) fusion->AddFrame({view, {Observe("tv", {3.0, -0.3, 0.0}, 0.05)}, nullptr, nullptr});
  const auto objects = fusion->Objects();
  ASSERT_EQ(objects.size(), 1u);
  EXPECT_EQ(objects[0].class_name, "tv");
}

TEST(SemnavFusion, ConfirmedObjectMissedInViewIsRemovedButNotWhenOutOfView) {
  const Eigen::Vector3d p(3.0, 0.0, 0.0);
  auto fusion = Make("semnav");
  const projection::CameraView facing = ViewAt(0.0, 0.0, 0.0);
  const projection::CameraView away = ViewAt(0.0, 0.0, M_PI);
  for (int f = 0; f < 4; ++f) fusion->AddFrame({facing, {Observe("chair", p, 0.05)}, nullptr, nullptr});
  ASSERT_EQ(fusion->Objects().size(), 1u);
  // Looking away for a long time costs nothing.
  for (int f = 0; f < 50; ++f) fusion->AddFrame({away, {}, nullptr, nullptr});
  ASSERT_EQ(fusion->Objects().size(), 1u);
  // Looking at the spot and not seeing it: removed.
  for (int f = 0; f < 30; ++f) fusion->AddFrame({facing, {}, nullptr, nullptr});
  EXPECT_TRUE(fusion->Objects().empty());
}

TEST(SemnavFusion, OccupiedGridCellOnTheLineOfSightMeansNotExpected) {
  const Eigen::Vector3d p(3.0, 0.0, 0.0);
  msg::OccupancyGrid grid;
  grid.info.resolution = 0.1f;
  grid.info.width = 60;
  grid.info.height = 40;
  grid.info.origin = Pose3::FromPose2(Pose2(-1.0, -2.0, 0.0));
  grid.data.assign(60 * 40, msg::OccupancyGrid::kFree);
  for (std::uint32_t y = 0; y < 40; ++y) grid.at(25, y) = msg::OccupancyGrid::kOccupied;  // a wall at x = 1.5
  auto fusion = Make("semnav");
  const projection::CameraView facing = ViewAt(0.0, 0.0, 0.0);
  for (int f = 0; f < 4; ++f) fusion->AddFrame({facing, {Observe("chair", p, 0.05)}, nullptr, nullptr});
  for (int f = 0; f < 30; ++f) fusion->AddFrame({facing, {}, nullptr, &grid});
  EXPECT_EQ(fusion->Objects().size(), 1u);
}

TEST(SemnavFusion, BlurredFramesAreWeakerEvidence) {
  // Three detections of a cup in frames taken while turning fast confirm nothing (0.6 of a sighting
  // each, K = 3); the same three in still frames confirm it; two more blurred ones do too.
  const Eigen::Vector3d p(2.5, 0.0, 0.0);
  for (const double speed : {0.0, 1.0}) {
    auto fusion = Make("semnav");
    projection::CameraView view = ViewAt(0.0, 0.0, 0.0);
    view.angular_speed = speed;
    for (int f = 0; f < 3; ++f) fusion->AddFrame({view, {Observe("cup", p, 0.05)}, nullptr, nullptr});
    EXPECT_EQ(fusion->Objects().size(), speed > 0.0 ? 0u : 1u) << "angular speed " << speed;
    for (int f = 0; f < 2; ++f) fusion->AddFrame({view, {Observe("cup", p, 0.05)}, nullptr, nullptr});
    EXPECT_EQ(fusion->Objects().size(), 1u) << "angular speed " << speed;
  }
}

TEST(SemnavFusion, SameClassHypothesesCloserThanTheFootprintAllowsBecomeOne) {
  // Two tight clusters of "bed" 0.6 m apart: no Mahalanobis test joins them (2 cm jitter), but two
  // beds (1.5 m wide at least) cannot stand that close; two bottles 0.6 m apart stay two.
  std::mt19937 rng(5);
  std::normal_distribution<double> jitter(0.0, 0.02);
  for (const std::string name : {"bed", "bottle"}) {
    auto fusion = Make("semnav");
    for (int f = 0; f < 8; ++f) {
      FusionFrame frame{ViewAt(0.0, 0.0, 0.0), {}, nullptr, nullptr};
      for (const double y : {0.0, 0.6}) {
        frame.observations.push_back(Observe(name, {3.0 + jitter(rng), y + jitter(rng), 0.0}, 0.03));
      }
      fusion->AddFrame(frame);
    }
    EXPECT_EQ(fusion->Objects().size(), name == "bed" ? 1u : 2u) << name;
  }
}

TEST(FusionRegistry, KnowsItsBackendsAndRejectsOthers) {
  EXPECT_EQ(FusionBackendNames(), (std::vector<std::string>{"naive", "semnav"}));
  const auto unknown = CreateFusionBackend("kalman", FusionOptions{});
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.error().message.find("kalman"), std::string::npos);
  FusionOptions bad;
  bad.semnav.gate_chi2 = -1.0;
  const auto invalid = CreateFusionBackend("semnav", bad);
  ASSERT_FALSE(invalid.ok());
  EXPECT_NE(invalid.error().message.find("gate_chi2"), std::string::npos);
}

TEST(NaiveFusion, PlotsOnlyBeyondFifteenCentimetres) {
  auto naive = Make("naive");
  const projection::CameraView view = ViewAt(0.0, 0.0, 0.0);
  naive->AddFrame({view, {Observe("can", {2.0, 0.0, 0.0}, 0.05), Observe("can", {2.1, 0.0, 0.0}, 0.05),
                          Observe("bottle", {2.0, 0.16, 0.0}, 0.05)}, nullptr, nullptr});
  const auto plots = naive->Objects();
  ASSERT_EQ(plots.size(), 2u);
  EXPECT_EQ(plots[1].class_name, "bottle");
}

}  // namespace
}  // namespace semnav::objects
