#include "semnav/sim/scene.h"

#include <gtest/gtest.h>

#include <cmath>

#include "semnav/core/angle.h"
#include "semnav/core/frames.h"
#include "semnav/sim/world_io.h"

namespace semnav::sim {
namespace {

// One wall along x = 5 (faces at 4.9 and 5.1) and a chair-sized box; nothing else.
World TestWorld() {
  World world;
  world.wall_height = 2.5;
  world.walls.push_back({{5.0, -20.0}, {5.0, 20.0}, 0.2});
  WorldObject box;
  box.class_name = "refrigerator";
  box.class_id = 72;
  box.position = {2.0, 3.0, 0.0};
  box.size = {0.6, 0.8, 1.5};
  box.yaw = DegToRad(30.0);
  world.objects.push_back(box);
  WorldObject low;  // below the laser plane: invisible to it
  low.class_name = "book";
  low.class_id = 73;
  low.position = {2.0, -2.0, 0.0};
  low.size = {0.3, 0.3, 0.1};
  world.objects.push_back(low);
  return world;
}

TEST(SceneTest, LaserRangeToAWallAtAKnownAngle) {
  const World world = TestWorld();
  const Scene scene(world);
  for (double degrees : {-60.0, -30.0, 0.0, 10.0, 45.0}) {
    const double a = DegToRad(degrees);
    // The wall's near face is x = 4.9: range = 4.9 / cos(a), unless the ray meets the box first.
    const double range = scene.CastRay2D({0.0, 0.0}, a, 0.25, 30.0);
    EXPECT_NEAR(range, 4.9 / std::cos(a), 1e-9) << degrees;
  }
  EXPECT_TRUE(std::isinf(scene.CastRay2D({0.0, 0.0}, kPi, 0.25, 30.0)));  // looking away: no return
  EXPECT_TRUE(std::isinf(scene.CastRay2D({0.0, 0.0}, 0.0, 0.25, 4.0)));   // beyond max range
}

TEST(SceneTest, ScanMatchesSingleRaysAndHitsTheRotatedBox) {
  const World world = TestWorld();
  const Scene scene(world);
  const Pose2 laser(0.5, 0.2, DegToRad(20.0));
  const int beams = 361;
  const double increment = kPi / (beams - 1);
  std::vector<double> ranges;
  scene.CastScan(laser, 0.25, -kPi / 2, increment, beams, 30.0, ranges);
  int box_hits = 0;
  for (int k = 0; k < beams; ++k) {
    const double a = laser.theta() - kPi / 2 + k * increment;
    const double single = scene.CastRay2D(laser.translation(), a, 0.25, 30.0);
    if (std::isinf(single)) {
      EXPECT_TRUE(std::isinf(ranges[k])) << k;
    } else {
      EXPECT_NEAR(ranges[k], single, 1e-9) << k;
    }
    // A hit on the refrigerator lies on its boundary: in box coordinates one |coordinate| = half size.
    const Eigen::Vector2d p = laser.translation() + ranges[k] * Eigen::Vector2d(std::cos(a), std::sin(a));
    const Eigen::Vector2d local = Eigen::Rotation2Dd(-world.objects[0].yaw) * (p - Eigen::Vector2d(2.0, 3.0));
    if (std::abs(local.x()) < 0.31 && std::abs(local.y()) < 0.41) {
      ++box_hits;
      EXPECT_NEAR(std::max(std::abs(local.x()) / 0.3, std::abs(local.y()) / 0.4), 1.0, 1e-6);
    }
  }
  EXPECT_GT(box_hits, 5);
  // The low book never blocks a beam at 0.25 m.
  EXPECT_NEAR(scene.CastRay2D({0.0, -2.0}, 0.0, 0.25, 30.0), 4.9, 1e-9);
}

PinholeCamera TestCamera(bool distorted) {
  PinholeIntrinsics k{160, 120, 130.0, 130.0, 79.5, 59.5, {0, 0, 0, 0, 0}};
  if (distorted) k.distortion = {-0.05, 0.01, 0.0, 0.0, 0.0};
  return PinholeCamera::Create(k).ValueOrThrow();
}

TEST(SceneTest, DepthOfAKnownBoxBackProjectsOntoTheBox) {
  const World world = TestWorld();
  const Scene scene(world);
  // Camera 1 m tall, 10 deg down, at the origin looking at the refrigerator (yaw towards it).
  const double yaw = std::atan2(3.0, 2.0);
  const Pose3 T_world_camera = Pose3::FromPose2(Pose2(0, 0, yaw)) * CameraMountFromTilt({0, 0, 1.0}, DegToRad(10.0));
  for (bool distorted : {false, true}) {
    const PinholeCamera camera = TestCamera(distorted);
    RenderOutput out;
    scene.Render(camera, T_world_camera, false, 40.0, out);
    int box_pixels = 0;
    const int box_id = static_cast<int>(scene.boxes().size()) - 2;  // objects come after the walls
    ASSERT_EQ(scene.boxes()[box_id].kind, SurfaceKind::kObject);
    for (int v = 0; v < camera.height(); ++v) {
      for (int u = 0; u < camera.width(); ++u) {
        if (out.ids.at<int>(v, u) != box_id) continue;
        ++box_pixels;
        const Eigen::Vector3d p = T_world_camera * camera.BackProject({u, v}, out.depth.at<float>(v, u));
        const Eigen::Vector2d local = Eigen::Rotation2Dd(-world.objects[0].yaw) * (p.head<2>() - Eigen::Vector2d(2.0, 3.0));
        // On the surface: inside the box and on one of its faces (float depth: ~1e-6 relative).
        const double on_face = std::max({std::abs(local.x()) / 0.3, std::abs(local.y()) / 0.4, std::abs(p.z() - 0.75) / 0.75});
        EXPECT_NEAR(on_face, 1.0, 2e-3) << u << "," << v << (distorted ? " distorted" : "");
      }
    }
    EXPECT_GT(box_pixels, 200);
    EXPECT_EQ(out.visible_pixels[box_id], box_pixels);
  }
}

TEST(SceneTest, RasteriserAgreesWithRayCast) {
  const World world = LoadBuiltinWorld().ValueOrThrow();
  const Scene scene(world);
  const PinholeCamera camera = TestCamera(false);
  for (const Pose2& robot : {Pose2(3.0, 6.0, 0.3), Pose2(3.0, 3.0, 2.0), Pose2(17.0, 12.0, -1.2)}) {
    const Pose3 T_world_camera = Pose3::FromPose2(robot) * CameraMountFromTilt({0.1, 0, 0.9}, DegToRad(10.0));
    RenderOutput raster, exact;
    scene.Render(camera, T_world_camera, true, 40.0, raster);
    scene.RenderRayCast(camera, T_world_camera, true, 40.0, exact);
    int same_id = 0, close_depth = 0;
    const int n = camera.width() * camera.height();
    for (int v = 0; v < camera.height(); ++v) {
      for (int u = 0; u < camera.width(); ++u) {
        same_id += raster.ids.at<int>(v, u) == exact.ids.at<int>(v, u);
        close_depth += std::abs(raster.depth.at<float>(v, u) - exact.depth.at<float>(v, u)) <= 1e-3f * exact.depth.at<float>(v, u) + 1e-4f;
      }
    }
    // Only pixels on silhouette edges may differ.
    EXPECT_GT(same_id, 0.99 * n) << robot;
    EXPECT_GT(close_depth, 0.99 * n) << robot;
  }
}

}  // namespace
}  // namespace semnav::sim
