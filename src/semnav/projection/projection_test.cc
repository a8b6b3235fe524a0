// Projection against known answers: a synthetic detection with known depth and pose lands on the known
// world point; the floor ray of a known pixel hits the hand-computed point; a rendered cube's box
// cloud gives the cube's front face.

#include <gtest/gtest.h>

#include <cmath>

#include "semnav/core/angle.h"
#include "semnav/core/frames.h"
#include "semnav/core/testing/test_camera.h"
#include "semnav/projection/box_cloud.h"
#include "semnav/projection/class_priors.h"
#include "semnav/projection/depth_lookup.h"
#include "semnav/projection/floor_ray.h"

namespace semnav::projection {
namespace {

CameraView View(const Pose2& robot, const Pose3& mount) {
  return {testing::Vga525Camera(), WorldFromRobot(robot), mount};
}

msg::Detection2D Box(double cx, double cy, double w, double h, const std::string& name = "chair") {
  msg::Detection2D d;
  d.bbox = {cx, cy, w, h};
  d.class_name = name;
  d.class_id = 56;
  d.score = 0.9;
  return d;
}

// A depth image: `object_depth` inside the box's central half, `background` elsewhere in the box and
// image, and a hole of 0 at the exact box centre (3 x 3) to make the robust lookup work for it.
msg::DepthImage DepthWithObject(const msg::Detection2D& d, float object_depth, float background, bool hole) {
  msg::DepthImage depth;
  depth.depth_m = cv::Mat(480, 640, CV_32FC1, cv::Scalar(background));
  const cv::Rect central(static_cast<int>(d.bbox.center_x - 0.3 * d.bbox.size_x),
                         static_cast<int>(d.bbox.center_y - 0.3 * d.bbox.size_y),
                         static_cast<int>(0.6 * d.bbox.size_x), static_cast<int>(0.6 * d.bbox.size_y));
  depth.depth_m(central).setTo(object_depth);
  if (hole) {
    depth.depth_m(cv::Rect(static_cast<int>(d.bbox.center_x) - 1, static_cast<int>(d.bbox.center_y) - 1, 3, 3))
        .setTo(0.0f);
  }
  return depth;
}

TEST(DepthLookup, KnownDepthAndPoseLandOnTheKnownWorldPoint) {
  const CameraView view = View(Pose2(2.0, 1.0, 0.5), CameraMountFromTilt({0.1, 0.0, 0.5}, 0.2));
  const Eigen::Vector3d target(4.0, 2.5, 0.4);
  const Eigen::Vector3d p_camera = view.T_world_camera().inverse() * target;
  const Eigen::Vector2d pixel = *view.camera.Project(p_camera);
  const msg::Detection2D det = Box(pixel.x(), pixel.y(), 120, 200);  // a chair-sized box at ~2.5 m
  for (const auto method : {DepthLookupOptions::Method::kGaussian, DepthLookupOptions::Method::kRobustMedian}) {
    DepthLookupOptions options;
    options.method = method;
    options.centre_shift.enabled = false;  // the known point is the surface point
    const DepthLookupProjector projector(options);
    const auto observation =
        projector.Project(det, DepthWithObject(det, static_cast<float>(p_camera.z()), 6.0f, false), view);
    ASSERT_TRUE(observation.has_value());
    EXPECT_LT((observation->position - target).norm(), 1e-6);
    EXPECT_EQ(observation->class_name, "chair");
    // The covariance is the world-frame rotation of a positive definite camera-frame one.
    EXPECT_GT(observation->covariance.determinant(), 0.0);
  }
}

TEST(DepthLookup, CentreShiftMovesTheSurfacePointBackByHalfTheMetricWidth) {
  // Level camera at the origin looking along +x; a chair box 140 px wide at 2 m is 140 * 2 / 525 m
  // wide; a chair's footprint is square, so its centre is half that behind the surface.
  const CameraView view = View(Pose2(), CameraMountFromTilt({0.0, 0.0, 0.5}, 0.0));
  const msg::Detection2D det = Box(319.5, 239.5, 140, 240);
  const auto observation =
      DepthLookupProjector(DepthLookupOptions{}).Project(det, DepthWithObject(det, 2.0f, 5.0f, false), view);
  ASSERT_TRUE(observation.has_value());
  EXPECT_NEAR(observation->position.x(), 2.0 + 0.5 * 140.0 * 2.0 / 525.0, 1e-9);
  EXPECT_NEAR(observation->position.y(), 0.0, 1e-9);
  // More uncertain along the ray than across it.
  EXPECT_GT(observation->covariance(0, 0), observation->covariance(1, 1));
}

TEST(DepthLookup, RobustMedianSurvivesAHoleAndRejectsBackground) {
  const msg::Detection2D det = Box(320, 240, 100, 100);
  // 9 hole pixels at the centre: the 7x7 Gaussian still finds depth (valid weight ~0.7).
  msg::DepthImage depth = DepthWithObject(det, 2.0f, 5.0f, true);
  DepthLookupOptions options;
  const DepthLookupProjector robust(options);
  EXPECT_NEAR(*robust.LookupDepth(det.bbox, depth.depth_m), 2.0, 1e-6);
  // A larger hole defeats the Gaussian window but not the median of the central region.
  depth.depth_m(cv::Rect(316, 236, 9, 9)).setTo(std::numeric_limits<float>::quiet_NaN());
  options.method = DepthLookupOptions::Method::kGaussian;
  EXPECT_FALSE(DepthLookupProjector(options).LookupDepth(det.bbox, depth.depth_m).has_value());
  EXPECT_NEAR(*robust.LookupDepth(det.bbox, depth.depth_m), 2.0, 1e-6);
  // Out of range everywhere: nothing.
  depth.depth_m.setTo(20.0f);
  EXPECT_FALSE(robust.LookupDepth(det.bbox, depth.depth_m).has_value());
}

TEST(DepthLookup, RobustMedianPrefersTheNearObjectOverAFartherMajority) {
  // 40 % of the central region is the object at 1.5 m, 60 % a wall at 3 m: the nearest dominant mode
  // (>= half the strongest) is the object.
  cv::Mat depth(480, 640, CV_32FC1, cv::Scalar(3.0f));
  depth(cv::Rect(0, 0, 640, 480)).colRange(275, 295).setTo(1.5f);  // 20 of the 50 central columns
  const DepthLookupProjector robust{DepthLookupOptions{}};
  EXPECT_NEAR(*robust.LookupDepth({285, 240, 100, 100}, depth), 1.5, 1e-6);
}

TEST(SizePlausibility, ABoxTooSmallOrTooLargeForItsClassAtThatDepthIsRejected) {
  // A bed (typical 2.0 x 1.5 x 0.5 m) box of 300 x 120 px: at 4 m it spans 2.29 x 0.91 m (inside
  // [1.5, 2.5] x [0.5, 2.5]); at 1 m 0.57 x 0.23 m: (ln(1.5 / 0.57) / 0.3)^2 + (ln(0.5 / 0.23) / 0.3)^2.
  const PinholeCamera camera = testing::Vga525Camera();
  const SizePlausibilityOptions options;
  const msg::BoundingBox2D bed{320, 240, 300, 120};
  EXPECT_EQ(SizeImplausibility("bed", bed, 4.0, camera, options), 0.0);
  const double w = 300.0 / 525.0, h = 120.0 / 525.0;
  const double expected = std::pow(std::log(1.5 / w) / 0.3, 2) + std::pow(std::log(0.5 / h) / 0.3, 2);
  EXPECT_NEAR(SizeImplausibility("bed", bed, 1.0, camera, options), expected, 1e-9);
  EXPECT_GT(expected, options.max_chi2);
  // Cut by the left image border, its width is a lower bound: only the height counts.
  const msg::BoundingBox2D cut{150, 240, 300, 120};
  EXPECT_NEAR(SizeImplausibility("bed", cut, 1.0, camera, options), std::pow(std::log(0.5 / h) / 0.3, 2), 1e-9);
  // Too large: a cup box of 300 x 120 px at 4 m.
  EXPECT_GT(SizeImplausibility("cup", bed, 4.0, camera, options), options.max_chi2);
  // A class without a typical size is never rejected.
  EXPECT_EQ(SizeImplausibility("unicorn", bed, 1.0, camera, options), 0.0);
}

TEST(DepthLookup, AnOccluderThatMakesTheBoxImplausiblySmallIsSkippedForTheObjectBehind) {
  // A bed box whose central region is 70 % a post at 1 m (the nearest dominant depth) and 30 % the
  // bed at 4 m: at 1 m the box would be a 0.57 m bed, so the lookup takes the cluster behind it.
  const CameraView view = View(Pose2(), CameraMountFromTilt({0.0, 0.0, 0.9}, 0.0));
  const msg::Detection2D det = Box(319.5, 239.5, 300, 120, "bed");
  msg::DepthImage depth;
  depth.depth_m = cv::Mat(480, 640, CV_32FC1, cv::Scalar(4.0f));
  depth.depth_m.colRange(250, 355).setTo(1.0f);  // 105 of the 150 central columns
  DepthLookupOptions options;
  options.centre_shift.enabled = false;
  const auto observation = DepthLookupProjector(options).Project(det, depth, view);
  ASSERT_TRUE(observation.has_value());
  EXPECT_NEAR(observation->position.x(), 4.0, 1e-6);
  // Without the size test the post wins; with nothing plausible behind it, no observation.
  options.size_plausibility.enabled = false;
  EXPECT_NEAR(DepthLookupProjector(options).Project(det, depth, view)->position.x(), 1.0, 1e-6);
  options.size_plausibility.enabled = true;
  depth.depth_m.setTo(1.0f);
  EXPECT_FALSE(DepthLookupProjector(options).Project(det, depth, view).has_value());
}

TEST(FloorRay, KnownPixelsHitTheHandComputedFloorPoints) {
  // Camera 0.5 m above the floor, pitched 30 deg down, robot at (1, 2) facing +y.
  const double tilt = 30.0 * M_PI / 180.0;
  const CameraView view = View(Pose2(1.0, 2.0, M_PI / 2), CameraMountFromTilt({0.0, 0.0, 0.5}, tilt));
  FloorRayOptions options;
  options.bottom_fraction = 1.0;  // rules off: test eq. 1-6 alone
  options.side_margin_px = 0.0;
  options.centre_shift.enabled = false;
  const FloorRayProjector projector(options);
  // The principal point looks along the optical axis: 0.5 / tan(30 deg) ahead.
  const auto centre = projector.IntersectFloor({319.5, 239.5}, view.camera, view.T_world_camera());
  ASSERT_TRUE(centre.has_value());
  EXPECT_NEAR(centre->x(), 1.0, 1e-9);
  EXPECT_NEAR(centre->y(), 2.0 + 0.5 / std::tan(tilt), 1e-9);
  EXPECT_NEAR(centre->z(), 0.0, 1e-9);
  // A box whose bottom-centre (eq. 1-2) is 10 deg further down: 0.5 / tan(40 deg).
  const double v = 239.5 + 525.0 * std::tan(10.0 * M_PI / 180.0);
  const auto lower = projector.Project(Box(319.5, v - 30.0, 40.0, 60.0), view);
  ASSERT_TRUE(lower.has_value());
  EXPECT_NEAR(lower->position.x(), 1.0, 1e-9);
  EXPECT_NEAR(lower->position.y(), 2.0 + 0.5 / std::tan(40.0 * M_PI / 180.0), 1e-9);
  // Farther points are less certain along the viewing direction (world y here).
  EXPECT_GT(centre.has_value() ? projector.Project(Box(319.5, 219.5, 40, 40), view)->covariance(1, 1) : 0.0,
            lower->covariance(1, 1));
}

TEST(FloorRay, RejectsRaysAboveTheHorizonAndAppliesThePlottingRules) {
  const CameraView level = View(Pose2(), CameraMountFromTilt({0.0, 0.0, 0.5}, 0.0));
  const FloorRayProjector rules{FloorRayOptions{}};
  // Level camera, pixel above the principal point: the ray goes up, lambda < 0.
  EXPECT_FALSE(rules.IntersectFloor({320, 100}, level.camera, level.T_world_camera()).has_value());
  // The principal row is parallel to the floor.
  EXPECT_FALSE(rules.IntersectFloor({320, 239.5}, level.camera, level.T_world_camera()).has_value());
  // Plotting rules: bottom third (v >= 320) and 80 px from the sides.
  EXPECT_TRUE(rules.PassesPlottingRules({320, 400}, 640, 480));
  EXPECT_FALSE(rules.PassesPlottingRules({320, 300}, 640, 480));
  EXPECT_FALSE(rules.PassesPlottingRules({60, 400}, 640, 480));
  EXPECT_FALSE(rules.PassesPlottingRules({600, 400}, 640, 480));
  EXPECT_TRUE(rules.Project(Box(320, 380, 40, 40), level).has_value());
  EXPECT_FALSE(rules.Project(Box(320, 250, 40, 40), level).has_value());  // bottom at v = 270 < 320
}

TEST(FloorRay, PixelRulesScaleWithTheImageWidthAndBoxesCutByTheBottomBorderAreRejected) {
  FloorRayOptions options;
  options.bottom_margin_px = 4.0;
  const FloorRayProjector rules{options};
  // 80 px at 640 is 40 px at 320 (seed 002's 640 px images); the bottom margin 4 px -> 2 px.
  EXPECT_TRUE(rules.PassesPlottingRules({45, 200}, 320, 240));
  EXPECT_FALSE(rules.PassesPlottingRules({35, 200}, 320, 240));
  EXPECT_TRUE(rules.PassesPlottingRules({160, 237.5}, 320, 240));
  EXPECT_FALSE(rules.PassesPlottingRules({160, 238.5}, 320, 240));
  EXPECT_FALSE(rules.PassesPlottingRules({320, 477}, 640, 480));
  EXPECT_TRUE(rules.PassesPlottingRules({320, 475}, 640, 480));
  // Absolute pixels when the reference width is 0.
  options.reference_width_px = 0.0;
  EXPECT_FALSE(FloorRayProjector{options}.PassesPlottingRules({45, 200}, 320, 240));
  // A box whose bottom edge is the image's bottom row: its floor contact is below the image.
  const CameraView tilted = View(Pose2(), CameraMountFromTilt({0.0, 0.0, 0.9}, 0.26));
  EXPECT_FALSE(rules.Project(Box(320, 440, 60, 80), tilted).has_value());  // bottom at v = 480
  EXPECT_TRUE(FloorRayProjector{FloorRayOptions{}}.Project(Box(320, 440, 60, 80), tilted).has_value());
}

TEST(FloorRay, SemnavRulesWidenTheBandAndRejectBoxesOfAnImplausibleSizeAtTheFloorDistance) {
  // Level camera 0.5 m up (fx = fy = 525): a bottom edge at v = 239.5 + 87.5 meets the floor at
  // d = 0.5 * 525 / 87.5 = 3 m, where a chair (0.5 x 0.5 x 0.9 m) spans 87.5 x 157.5 px.
  const CameraView level = View(Pose2(), CameraMountFromTilt({0.0, 0.0, 0.5}, 0.0));
  FloorRayOptions semnav;
  ApplyPlottingRules(PlottingRules::kSemnav, semnav);
  FloorRayOptions seed002;
  ApplyPlottingRules(PlottingRules::kSeed002, seed002);
  const FloorRayProjector ours(semnav), paper(seed002);
  const double bottom = 239.5 + 87.5;
  const auto chair = ours.Project(Box(320, bottom - 78.75, 87.5, 157.5, "chair"), level);
  ASSERT_TRUE(chair.has_value());
  // The same pixels as a "cup" imply a 0.5 m wide, 0.9 m tall cup (typical 0.09 m): a cup on a table
  // or a box not standing on the floor. Seed 002's rules plot it anyway.
  EXPECT_FALSE(ours.Project(Box(320, bottom - 78.75, 87.5, 157.5, "cup"), level).has_value());
  EXPECT_TRUE(paper.Project(Box(320, bottom - 78.75, 87.5, 157.5, "cup"), level).has_value());
  // A chair box of 10 x 15 px at 3 m implies a 6 x 9 cm chair: too small, rejected.
  EXPECT_FALSE(ours.Project(Box(320, bottom - 7.5, 10, 15, "chair"), level).has_value());
  // The band: a bottom edge at v = 300 (above seed 002's bottom third, v >= 320) meets the floor at
  // 0.5 * 525 / 60.5 = 4.34 m, inside semnav's 6 m; a chair there spans 60 x 109 px.
  const double far = 0.5 * 525.0 / 60.5;
  const auto far_chair = ours.Project(Box(320, 300 - 54.5, 60, 109, "chair"), level);
  ASSERT_TRUE(far_chair.has_value());
  EXPECT_FALSE(paper.Project(Box(320, 300 - 54.5, 60, 109, "chair"), level).has_value());
  // (the centre shift moves the contact point back by half the chair's depth)
  EXPECT_NEAR(far_chair->position.x(), far + 0.25, 0.05);
  // Farther floor points are less certain: the ray-plane depth error grows ~ d^2 / (f h).
  EXPECT_GT(far_chair->covariance(0, 0), 1.5 * chair->covariance(0, 0));
}

TEST(FloorRay, TheGrossErrorCovarianceCoversABottomEdgeOffTheFloorContact) {
  // The monocular mount of the built-in world (0.9 m, 15 deg down), a chair box 150 px tall with its
  // bottom edge at v = 330, and the same box with the bottom edge 30 % of its height higher (cut
  // short: seed 002's second cluster): the cut one lands farther along the ray, outside the gate of
  // the object's converged estimate (whose covariance is small next to one view's) under its ordinary
  // covariance, inside it under the gross one.
  const CameraView view = View(Pose2(), CameraMountFromTilt({0.0, 0.0, 0.9}, 15.0 * kPi / 180.0));
  FloorRayOptions options;
  ApplyPlottingRules(PlottingRules::kSemnav, options);
  options.size_check.enabled = false;
  options.centre_shift.enabled = false;
  const FloorRayProjector ours(options);
  const auto good = ours.Project(Box(320, 330 - 75, 90, 150), view);
  const auto cut = ours.Project(Box(320, 330 - 45 - 52.5, 90, 105), view);
  ASSERT_TRUE(good && cut);
  const Eigen::Vector2d d = (cut->position - good->position).head<2>();
  const auto a = ours.IntersectFloor({320, 330}, view.camera, view.T_world_camera());
  const auto b = ours.IntersectFloor({320, 285}, view.camera, view.T_world_camera());
  ASSERT_TRUE(a && b);
  EXPECT_NEAR(d.x(), b->x() - a->x(), 1e-9);
  EXPECT_GT(d.x(), 0.4);
  const auto chi2 = [&](const Eigen::Matrix3d& c) { return d.dot(c.topLeftCorner<2, 2>().ldlt().solve(d)); };
  // A hypothesis updated many times: its covariance is at semnav fusion's floor (process noise 3 cm,
  // min sigma 1 cm).
  const Eigen::Matrix3d converged = (0.03 * 0.03 + 0.01 * 0.01) * Eigen::Matrix3d::Identity();
  EXPECT_GT(chi2(converged + cut->covariance), 9.21);
  EXPECT_LT(chi2(converged + cut->gross_covariance), 9.21);
  // Lateral spread is the ordinary one (the mode is along the ray only); none without the option.
  EXPECT_NEAR(cut->gross_covariance(1, 1), cut->covariance(1, 1), 1e-6);
  options.contact_error_fraction_v = 0.0;
  EXPECT_TRUE(FloorRayProjector(options).Project(Box(320, 255, 90, 150), view)->gross_covariance.isZero());
}

TEST(FloorRay, BoxRelativePixelNoiseMakesATallerBoxLessCertainAlongTheRay) {
  const CameraView level = View(Pose2(), CameraMountFromTilt({0.0, 0.0, 0.5}, 0.0));
  FloorRayOptions options;
  options.bottom_fraction = 1.0;
  options.side_margin_px = 0.0;
  options.centre_shift.enabled = false;
  // Same bottom edge (v = 327, 3 m), box heights 40 and 160 px.
  const auto along = [&](double relative, double height) {
    options.relative_sigma_v = relative;
    return FloorRayProjector(options).Project(Box(320, 327 - 0.5 * height, 40, height, "umbrella"), level)->covariance(0, 0);
  };
  EXPECT_NEAR(along(0.0, 40), along(0.0, 160), 1e-12);
  // sigma_v = 4 + 0.05 h px: 6 px and 12 px; the along-ray variance ~ sigma_v^2 (d^2 / (f h))^2 + model.
  const double model = options.model_sigma * options.model_sigma;
  const double k = std::pow(3.0 * 3.0 / (525.0 * 0.5), 2);
  EXPECT_NEAR(along(0.05, 40), model + k * 36.0 + 1e-4 * 36.0, 2e-3);  // height 1 cm: d / h = 6 m/m
  EXPECT_GT(along(0.05, 160), 3.0 * along(0.05, 40) - 2.0 * model);
}

// Ray / axis-aligned box intersection (slab method): the entry distance or +inf.
double HitBox(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  double t0 = 0.0, t1 = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    const double a = (lo[k] - o[k]) / d[k], b = (hi[k] - o[k]) / d[k];
    t0 = std::max(t0, std::min(a, b));
    t1 = std::min(t1, std::max(a, b));
  }
  return t0 <= t1 ? t0 : std::numeric_limits<double>::infinity();
}

TEST(BoxCloud, RenderedCubeGivesItsFrontFaceAsAnOrientedBox) {
  // Level camera at 0.2 m, a 0.4 m cube centred at (3, 0, 0.2), a wall at x = 5, the floor at z = 0.
  const CameraView view = View(Pose2(), CameraMountFromTilt({0.0, 0.0, 0.2}, 0.0));
  const Pose3 T_world_camera = view.T_world_camera();
  const Eigen::Vector3d lo(2.8, -0.2, 0.0), hi(3.2, 0.2, 0.4);
  msg::DepthImage depth;
  depth.depth_m = cv::Mat(480, 640, CV_32FC1);
  for (int v = 0; v < 480; ++v) {
    for (int u = 0; u < 640; ++u) {
      const Eigen::Vector3d ray_camera = view.camera.BackProject({u, v}, 1.0);  // z = 1
      const Eigen::Vector3d d = T_world_camera.rotation() * ray_camera;
      const Eigen::Vector3d o = T_world_camera.translation();
      double t = HitBox(o, d, lo, hi);
      t = std::min(t, (5.0 - o.x()) / d.x());
      if (d.z() < 0.0) t = std::min(t, -o.z() / d.z());
      depth.depth_m.at<float>(v, u) = static_cast<float>(t);  // depth = t because ray_camera.z = 1
    }
  }
  const auto top_left = *view.camera.Project(T_world_camera.inverse() * Eigen::Vector3d(2.8, 0.2, 0.4));
  const auto bottom_right = *view.camera.Project(T_world_camera.inverse() * Eigen::Vector3d(2.8, -0.2, 0.0));
  const msg::Detection2D det = Box(0.5 * (top_left.x() + bottom_right.x()), 0.5 * (top_left.y() + bottom_right.y()),
                                   bottom_right.x() - top_left.x() + 10, bottom_right.y() - top_left.y() + 10);
  BoxCloud cloud;
  const auto observation = BoxCloudProjector(BoxCloudOptions{}).Project(det, depth, view, &cloud);
  ASSERT_TRUE(observation.has_value());
  EXPECT_GT(cloud.points_world.size(), 50u);
  for (const auto& p : cloud.points_world) EXPECT_NEAR(p.x(), 2.8, 0.02);  // wall and floor rejected
  // The front face is at 2.8; the centre shift (square footprint, 0.4 m wide) puts the centre at 3.0.
  EXPECT_NEAR(observation->position.x(), 3.0, 0.03);
  EXPECT_NEAR(observation->position.y(), 0.0, 0.03);
  EXPECT_NEAR(observation->position.z(), 0.215, 0.03);     // floor clearance cuts the lowest 3 cm
  EXPECT_NEAR(std::abs(observation->yaw), M_PI / 2, 0.05);  // the face runs along world y
  EXPECT_NEAR(observation->size.x(), 0.4, 0.05);
  EXPECT_NEAR(observation->size.z(), 0.37, 0.05);
}

TEST(Options, ValidateNamesTheField) {
  DepthLookupOptions depth;
  depth.gaussian_size = 6;
  EXPECT_NE(depth.Validate().find("gaussian_size"), std::string::npos);
  FloorRayOptions ray;
  ray.bottom_fraction = 0.0;
  EXPECT_NE(ray.Validate().find("bottom_fraction"), std::string::npos);
  BoxCloudOptions cloud;
  cloud.voxel_size = 0.0;
  EXPECT_NE(cloud.Validate().find("voxel_size"), std::string::npos);
}

}  // namespace
}  // namespace semnav::projection
