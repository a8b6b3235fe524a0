#include "semnav/core/pinhole_camera.h"

#include <gtest/gtest.h>

#include <random>

namespace semnav {
namespace {

PinholeCamera TumCamera(bool distorted) {
  PinholeIntrinsics k;
  k.width = 640;
  k.height = 480;
  k.fx = 517.3;
  k.fy = 516.5;
  k.cx = 318.6;
  k.cy = 255.3;
  if (distorted) k.distortion = {0.2624, -0.9531, -0.0054, 0.0026, 1.1633};  // TUM fr1 (freiburg1)
  return PinholeCamera::Create(k).value();
}

TEST(PinholeCamera, HandComputedPixel) {
  const PinholeCamera camera = TumCamera(false);
  // u = 517.3 * 0.5 / 2 + 318.6 = 447.925; v = 516.5 * (-0.25) / 2 + 255.3 = 190.7375.
  const auto pixel = camera.Project({0.5, -0.25, 2.0});
  ASSERT_TRUE(pixel.has_value());
  EXPECT_NEAR(pixel->x(), 447.925, 1e-9);
  EXPECT_NEAR(pixel->y(), 190.7375, 1e-9);
  EXPECT_FALSE(camera.Project({0.0, 0.0, -1.0}).has_value());
}

TEST(PinholeCamera, ProjectBackProjectRoundTrip) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (bool distorted : {false, true}) {
    const PinholeCamera camera = TumCamera(distorted);
    for (int i = 0; i < 500; ++i) {
      const Eigen::Vector2d pixel(40.0 + 560.0 * u(rng), 40.0 + 400.0 * u(rng));
      const double depth = 0.3 + 5.0 * u(rng);
      const Eigen::Vector3d p = camera.BackProject(pixel, depth);
      EXPECT_NEAR(p.z(), depth, 1e-12);
      const auto back = camera.Project(p);
      ASSERT_TRUE(back.has_value());
      EXPECT_NEAR((*back - pixel).norm(), 0.0, 1e-6) << "distorted=" << distorted;
    }
  }
}

TEST(PinholeCamera, RejectsNonPositiveFocalLength) {
  PinholeIntrinsics k;
  k.width = 10;
  k.height = 10;
  k.fx = 0.0;
  k.fy = 1.0;
  const auto camera = PinholeCamera::Create(k);
  ASSERT_FALSE(camera.ok());
  EXPECT_EQ(camera.error().field, "fx/fy");
}

}  // namespace
}  // namespace semnav
