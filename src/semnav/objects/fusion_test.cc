// Fusion backends against simulated observation streams with known truth.

#include "semnav/objects/fusion.h"

#include <gtest/gtest.h>

#include <random>

#include "semnav/core/frames.h"
#include "semnav/core/testing/test_camera.h"
#include "semnav/objects/evaluation.h"

namespace semnav::objects {
namespace {

projection::CameraView ViewAt(double x, double y, double yaw) {
  return {testing::Vga525Camera(), WorldFromRobot(Pose2(x, y, yaw)),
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

// A blurred frame's typical wrong-or-weak box: scored below SemnavFusionOptions::blur_confident_score.
projection::ObjectObservation Unsure(const std::string& name, const Eigen::Vector3d& p, double sigma) {
  projection::ObjectObservation z = Observe(name, p, sigma);
  z.score = 0.45;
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
  // Three detections of a cup in frames taken while turning fast confirm nothing when blurred
  // agreement never grants the creator (the first counts 0.4 of a sighting, the two that land on it
  // count fully: 2.4 < K = 3); the same three in still frames confirm it; two more blurred ones do too.
  const Eigen::Vector3d p(2.5, 0.0, 0.0);
  FusionOptions options;
  options.semnav.blurred_agreements_to_grant = 0;
  for (const double speed : {0.0, 1.0}) {
    auto fusion = std::move(CreateFusionBackend("semnav", options)).ValueOrThrow();
    projection::CameraView view = ViewAt(0.0, 0.0, 0.0);
    view.angular_speed = speed;
    for (int f = 0; f < 3; ++f) fusion->AddFrame({view, {Unsure("cup", p, 0.05)}, nullptr, nullptr});
    EXPECT_EQ(fusion->Objects().size(), speed > 0.0 ? 0u : 1u) << "angular speed " << speed;
    for (int f = 0; f < 2; ++f) fusion->AddFrame({view, {Unsure("cup", p, 0.05)}, nullptr, nullptr});
    EXPECT_EQ(fusion->Objects().size(), 1u) << "angular speed " << speed;
  }
}

TEST(SemnavFusion, ConfidentDetectionsInBlurredFramesCountAsSharp) {
  // A chair seen only while turning (a robot turning in place at a waypoint): two blurred views
  // scored 0.8 count fully, 2 sightings; the third confirms it (K = 3). The same views scored 0.45
  // (what blur's wrong boxes score) count 0.4 for the creator: 2.4 < 3 after three, so nothing.
  // blur_confident_score = 0 restores the frame-only rule: the confident views are weak too.
  const Eigen::Vector3d p(2.5, 0.0, 0.45);
  for (const double threshold : {0.0, 0.7}) {
    for (const double score : {0.45, 0.8}) {
      FusionOptions options;
      options.semnav.blur_confident_score = threshold;
      auto fusion = std::move(CreateFusionBackend("semnav", options)).ValueOrThrow();
      projection::CameraView view = ViewAt(0.0, 0.0, 0.0);
      view.angular_speed = 0.5;
      for (int f = 0; f < 3; ++f) {
        projection::ObjectObservation z = Observe("chair", p, 0.1);
        z.score = score;
        fusion->AddFrame({view, {z}, nullptr, nullptr});
        if (f == 1) {
          EXPECT_TRUE(fusion->Objects().empty());
        }
      }
      const bool confirmed = threshold > 0.0 && score >= threshold;
      EXPECT_EQ(fusion->Objects().size(), confirmed ? 1u : 0u) << "threshold " << threshold << " score " << score;
    }
  }
}

TEST(SemnavFusion, SharpViewsThatAgreeWithABlurredCreatorGrantItsWithheldEvidence) {
  // One blurred sighting (0.4) and two sharp ones on the same spot: 2.4 < K = 3 without the symmetric
  // agreement rule; with it the blurred creator counts fully (3.0) and the cup is confirmed.
  const Eigen::Vector3d p(2.5, 0.0, 0.0);
  for (const bool grant : {false, true}) {
    FusionOptions options;
    options.semnav.blur_agree_grants_creator = grant;
    auto fusion = std::move(CreateFusionBackend("semnav", options)).ValueOrThrow();
    projection::CameraView view = ViewAt(0.0, 0.0, 0.0);
    view.angular_speed = 1.0;
    fusion->AddFrame({view, {Unsure("cup", p, 0.05)}, nullptr, nullptr});
    view.angular_speed = 0.0;
    for (int f = 0; f < 2; ++f) fusion->AddFrame({view, {Observe("cup", p, 0.05)}, nullptr, nullptr});
    EXPECT_EQ(fusion->Objects().size(), grant ? 1u : 0u) << "grant " << grant;
  }
}

TEST(SemnavFusion, AChainOfThreeAgreeingBlurredViewsIsConfirmedTwoAreNot) {
  // Turning in place past a chair: blurred views only. The creator counts 0.4 and each agreeing view
  // 1; the second agreeing blurred view grants the creator's withheld 0.6 (blurred_agreements_to_grant
  // = 2): 0.4 + 1 + 1 + 0.6 = 3 = K. Two views (1.4), or a creator no later view agrees with, are not.
  const Eigen::Vector3d p(2.5, 0.0, 0.45);
  for (const int needed : {0, 2}) {
    FusionOptions options;
    options.semnav.blurred_agreements_to_grant = needed;
    auto fusion = std::move(CreateFusionBackend("semnav", options)).ValueOrThrow();
    projection::CameraView view = ViewAt(0.0, 0.0, 0.0);
    view.angular_speed = 0.5;
    for (int f = 0; f < 2; ++f) fusion->AddFrame({view, {Unsure("chair", p, 0.1)}, nullptr, nullptr});
    EXPECT_TRUE(fusion->Objects().empty()) << "needed " << needed;
    fusion->AddFrame({view, {Unsure("chair", p + Eigen::Vector3d(0.03, 0.0, 0.0), 0.1)}, nullptr, nullptr});
    EXPECT_EQ(fusion->Objects().size(), needed == 2 ? 1u : 0u) << "needed " << needed;
  }
  // Blurred boxes scattered around a spot (each outside the agreement distance of the estimate) stay
  // weak: five of them are not an object.
  auto fusion = Make("semnav");
  projection::CameraView view = ViewAt(0.0, 0.0, 0.0);
  view.angular_speed = 0.5;
  for (const double dy : {0.0, 0.2, -0.2, 0.35, -0.35}) {
    fusion->AddFrame({view, {Unsure("chair", p + Eigen::Vector3d(0.0, dy, 0.0), 0.1)}, nullptr, nullptr});
  }
  EXPECT_TRUE(fusion->Objects().empty());
}

// A chair view whose box bottom was off the floor contact: sigma 0.5 m more along the ray (+x).
projection::ObjectObservation ChairWithContactError(const Eigen::Vector3d& at) {
  projection::ObjectObservation z = Observe("chair", at, 0.06);
  z.gross_covariance = z.covariance;
  z.gross_covariance(0, 0) += 0.5 * 0.5;
  return z;
}

std::unique_ptr<FusionBackend> FusionAbsorbingGrossErrors(bool absorb) {
  FusionOptions options;
  options.semnav.absorb_gross_errors = absorb;
  return std::move(CreateFusionBackend("semnav", options)).ValueOrThrow();
}

TEST(SemnavFusion, GrossErrorViewsOfAWellSeenObjectStartNoSecondOne) {
  // A chair seen 4 times at 3 m, then 3 views whose box bottom was off its floor contact: they land
  // 0.6 m farther along the viewing ray (+x), outside the gate, but inside their gross-error
  // covariance (sigma 0.5 m along the ray). Absorbed: one chair; without the rule the 3 agreeing
  // gross views become a second chair. The same views 0.6 m to the side (across the ray) are a
  // second chair either way.
  const Eigen::Vector3d p(3.0, 0.0, 0.45);
  for (const bool absorb : {false, true}) {
    for (const Eigen::Vector3d& offset : {Eigen::Vector3d(0.6, 0.0, 0.0), Eigen::Vector3d(0.0, 0.6, 0.0)}) {
      auto fusion = FusionAbsorbingGrossErrors(absorb);
      const projection::CameraView view = ViewAt(0.0, 0.0, 0.0);
      for (int f = 0; f < 4; ++f) fusion->AddFrame({view, {Observe("chair", p, 0.06)}, nullptr, nullptr});
      for (int f = 0; f < 3; ++f) fusion->AddFrame({view, {ChairWithContactError(p + offset)}, nullptr, nullptr});
      const bool along = offset.x() > 0.0;
      EXPECT_EQ(fusion->Objects().size(), absorb && along ? 1u : 2u) << "absorb " << absorb << " along " << along;
    }
  }
}

TEST(SemnavFusion, AGrossErrorHypothesisStartedBeforeTheObjectWasWellSeenIsAbsorbed) {
  // A chair seen once at 3 m, then 3 views whose box bottom was off its floor contact, 0.6 m farther
  // along the ray: the chair has 1 sighting < K, so the first gross view starts a hypothesis and the
  // other two agree with it (3 sightings: confirmed). Five more sharp views of the chair make it the
  // better-supported one, and the gross hypothesis lies within its gate under the creator's
  // gross-error covariance: absorbed, one chair. Without the rule two; 0.6 m across the ray (where a
  // bottom-edge error cannot put a point) two either way.
  const Eigen::Vector3d p(3.0, 0.0, 0.45);
  for (const bool absorb : {false, true}) {
    for (const Eigen::Vector3d& offset : {Eigen::Vector3d(0.6, 0.0, 0.0), Eigen::Vector3d(0.0, 0.6, 0.0)}) {
      auto fusion = FusionAbsorbingGrossErrors(absorb);
      const projection::CameraView view = ViewAt(0.0, 0.0, 0.0);
      fusion->AddFrame({view, {Observe("chair", p, 0.06)}, nullptr, nullptr});
      for (int f = 0; f < 3; ++f) fusion->AddFrame({view, {ChairWithContactError(p + offset)}, nullptr, nullptr});
      EXPECT_EQ(fusion->Objects().size(), 1u) << "the gross hypothesis alone is confirmed";
      for (int f = 0; f < 5; ++f) fusion->AddFrame({view, {Observe("chair", p, 0.06)}, nullptr, nullptr});
      const bool along = offset.x() > 0.0;
      const auto objects = fusion->Objects();
      ASSERT_EQ(objects.size(), absorb && along ? 1u : 2u) << "absorb " << absorb << " along " << along;
      if (objects.size() == 1) {
        EXPECT_LT((objects[0].position - p).head<2>().norm(), 0.05);
      }
    }
  }
}

TEST(SemnavFusion, BlurredLabelsCountTheirFrameWeightInTheClassVote) {
  // Five blurred boxes labelled "bed" on one spot (seed 002's blur cluster under a similar class),
  // then a dining table seen sharply 3 times there. The boxes agree with each other, so as evidence
  // they count fully (4.4 sightings: confirmed), but their labels weigh 0.4 each (2.0 < 3 sharp
  // table votes): the merged object is a dining table (unweighted votes would say bed, 5 > 3).
  const Eigen::Vector3d p(3.0, 0.0, 0.38);
  auto fusion = Make("semnav");
  projection::CameraView view = ViewAt(0.0, 0.0, 0.0);
  view.angular_speed = 1.0;
  for (int f = 0; f < 5; ++f) fusion->AddFrame({view, {Unsure("bed", p, 0.05)}, nullptr, nullptr});
  ASSERT_EQ(fusion->Objects().size(), 1u);
  EXPECT_EQ(fusion->Objects()[0].class_name, "bed");
  view.angular_speed = 0.0;
  for (int f = 0; f < 3; ++f) fusion->AddFrame({view, {Observe("dining table", p, 0.05)}, nullptr, nullptr});
  const auto objects = fusion->Objects();
  ASSERT_EQ(objects.size(), 1u);
  EXPECT_EQ(objects[0].class_name, "dining table");
  EXPECT_EQ(objects[0].observations, 8);
}

TEST(SemnavFusion, ScatteredBlurredBoxesConfirmNothingWhereAgreeingOnesDo) {
  // Motion blur misplaces boxes: blurred observations scattered around a spot (each gating with the
  // hypothesis, none within the agreement bound) count 0.4 of a sighting each, so six of them
  // (2.4) confirm nothing; six that land on the same spot do.
  const std::vector<Eigen::Vector2d> offsets = {{0.0, 0.0},  {0.12, 0.0}, {-0.12, 0.02}, {0.0, 0.13},
                                                {0.02, -0.13}, {0.12, 0.12}};
  for (const bool scattered : {true, false}) {
    auto fusion = Make("semnav");
    projection::CameraView view = ViewAt(0.0, 0.0, 0.0);
    view.angular_speed = 1.0;
    for (const Eigen::Vector2d& d : offsets) {
      const Eigen::Vector3d p = Eigen::Vector3d(2.5, 0.0, 0.4) + (scattered ? Eigen::Vector3d(d.x(), d.y(), 0.0)
                                                                            : Eigen::Vector3d::Zero());
      fusion->AddFrame({view, {Unsure("cup", p, 0.05)}, nullptr, nullptr});
    }
    EXPECT_EQ(fusion->Objects().size(), scattered ? 0u : 1u) << (scattered ? "scattered" : "agreeing");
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
