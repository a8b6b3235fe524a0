// The surface-to-centre shift of class_priors.h against closed-form footprint geometry.

#include "semnav/projection/class_priors.h"

#include <gtest/gtest.h>

#include <cmath>

namespace semnav::projection {
namespace {

TEST(CentreShift, IsUnbiasedOverTheUnknownYawOfAnElongatedFootprint) {
  // A couch of the class's typical footprint (1.8 x 0.8) seen at every yaw theta relative to the ray
  // (1 degree steps): it is W = 1.8 sin(theta) + 0.8 cos(theta) wide across the ray and its centre
  // lies D / 2 = (1.8 cos(theta) + 0.8 sin(theta)) / 2 behind its nearest point. The shift from W
  // alone cannot be exact for every yaw (oblique and face-on views can be equally wide), but over
  // the yaws it is unbiased (two axis-aligned hypotheses alone were 0.31 m short on average, RMS
  // 0.38 m), and the covariance grows along the ray only.
  double sum = 0.0, sum2 = 0.0;
  const int n = 90;
  for (int k = 0; k < n; ++k) {
    const double theta = (k + 0.5) * M_PI / 180.0;
    ObjectObservation o;
    o.class_name = "couch";
    o.position = {2.0, 0.0, 0.4};
    o.covariance = 0.01 * Eigen::Matrix3d::Identity();
    const double width = 1.8 * std::sin(theta) + 0.8 * std::cos(theta);
    ShiftSurfaceToCentre(o, Eigen::Vector3d(0.0, 0.0, 0.9), width, 0.0, CentreShiftOptions{});
    const double error = (o.position.x() - 2.0) - 0.5 * (1.8 * std::cos(theta) + 0.8 * std::sin(theta));
    sum += error;
    sum2 += error * error;
    EXPECT_NEAR(o.position.y(), 0.0, 1e-12);
    EXPECT_GT(o.covariance(0, 0), 0.01);
    EXPECT_NEAR(o.covariance(1, 1), 0.01, 1e-12);
  }
  EXPECT_NEAR(sum / n, 0.0, 0.03);
  EXPECT_LT(std::sqrt(sum2 / n), 0.25);
}

TEST(CentreShift, AWidthCutByTheImageSideIsALowerBound) {
  // A chair (typical footprint 0.5 x 0.5) whose box is cut by the image's side shows 0.1 m of its
  // width. Taken as its width, the centre would be 0.05 m behind the surface; as a lower bound the
  // real width is what the size prior says, so the centre is about half the prior's mean depth
  // along the ray behind it: 0.5 (cos + sin) averaged over yaws, 0.64 m, times the log-normal mean
  // scale 1.03, halved: 0.33 m. A width above the prior moves it farther than the prior alone.
  const auto shift = [](double width, bool truncated) {
    ObjectObservation o;
    o.class_name = "chair";
    o.position = {2.0, 0.0, 0.45};
    ShiftSurfaceToCentre(o, Eigen::Vector3d(0.0, 0.0, 0.9), width, 0.0, CentreShiftOptions{}, truncated);
    return o.position.x() - 2.0;
  };
  EXPECT_NEAR(shift(0.1, false), 0.05, 1e-6);
  EXPECT_NEAR(shift(0.1, true), 0.5 * 0.5 * (4.0 / M_PI) * std::exp(0.5 * 0.25 * 0.25), 0.01);
  EXPECT_GT(shift(0.7, true), shift(0.7, false));
  msg::BoundingBox2D box{10.0, 100.0, 20.0, 40.0};  // centre (10, 100): min_x = 0
  EXPECT_TRUE(CutBySides(box, 640, CentreShiftOptions{}));
  box.center_x = 320.0;
  EXPECT_FALSE(CutBySides(box, 640, CentreShiftOptions{}));
}

}  // namespace
}  // namespace semnav::projection
