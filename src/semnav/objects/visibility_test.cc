// ExpectedDetectionQuality (visibility.h) on hand-built depth scenes with hand-computed answers.

#include "semnav/objects/visibility.h"

#include <gtest/gtest.h>

#include "semnav/core/frames.h"
#include "semnav/core/testing/test_camera.h"

namespace semnav::objects {
namespace {

// A camera 1 m up looking along +x (level), with a depth image that is `far` everywhere except the
// columns [u0, u1), which are `near`.
struct DepthScene {
  projection::CameraView view;
  msg::DepthImage depth;
};
DepthScene LevelCamera(float far, float near, int u0, int u1) {
  DepthScene scene{{testing::Vga525Camera(), WorldFromRobot(Pose2()), CameraMountFromTilt({0.0, 0.0, 1.0}, 0.0)}, {}};
  scene.depth.depth_m = cv::Mat(480, 640, CV_32FC1, cv::Scalar(far));
  if (u1 > u0) scene.depth.depth_m.colRange(u0, u1).setTo(near);
  return scene;
}

TEST(Visibility, DetectionQualityFallsWithOcclusionTruncationSizeAndRange) {
  const VisibilityOptions options;
  const Eigen::Vector3d chair(0.5, 0.5, 0.9);
  // A chair 2.5 m ahead at the image centre, nothing in front of it: a full-quality view.
  const DepthScene clear = LevelCamera(2.6f, 0.0f, 0, 0);
  EXPECT_DOUBLE_EQ(ExpectedDetectionQuality({2.5, 0.0, 1.0}, chair, clear.view, &clear.depth, nullptr, options), 1.0);
  // Something 1 m away fills the image's left half: the chair (u = 319.5 +- 52.5 px) has half its
  // silhouette samples occluded -> (0.5 - 0.25) / (0.75 - 0.25) of the quality.
  const DepthScene half = LevelCamera(2.6f, 1.0f, 0, 320);
  EXPECT_NEAR(ExpectedDetectionQuality({2.5, 0.0, 1.0}, chair, half.view, &half.depth, nullptr, options), 0.5, 1e-9);
  // Entirely hidden: not expected.
  const DepthScene hidden = LevelCamera(2.6f, 1.0f, 0, 640);
  EXPECT_EQ(ExpectedDetectionQuality({2.5, 0.0, 1.0}, chair, hidden.view, &hidden.depth, nullptr, options), 0.0);
  // A cup (10 cm) 2.5 m away is 21 px = 0.044 of the image height: (0.044 - 0.02) / 0.06 of the quality.
  const double cup = ExpectedDetectionQuality({2.5, 0.0, 1.0}, {0.09, 0.09, 0.1}, clear.view, &clear.depth, nullptr,
                                              options);
  EXPECT_NEAR(cup, (525.0 * 0.1 / 2.5 / 480.0 - 0.02) / 0.06, 1e-9);
  // At 4 m, between full_quality_range (3 m) and max_range (5 m): half the quality.
  const DepthScene far = LevelCamera(4.1f, 0.0f, 0, 0);
  EXPECT_NEAR(ExpectedDetectionQuality({4.0, 0.0, 1.0}, chair, far.view, &far.depth, nullptr, options), 0.5, 1e-9);
  // Its centre 26 px from the right image border: of the four sample columns (+-13, +-39 px) the
  // rightmost is outside the image, (3/4)^2 of the quality.
  const double u_edge_y = -320.5 / 525.0 * 2.5;  // world y of the image's right border at 2.5 m
  EXPECT_NEAR(ExpectedDetectionQuality({2.5, u_edge_y + 0.125, 1.0}, chair, clear.view, &clear.depth, nullptr, options),
              0.5625, 1e-9);
}

}  // namespace
}  // namespace semnav::objects
