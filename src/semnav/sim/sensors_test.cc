#include "semnav/sim/sensors.h"

#include <gtest/gtest.h>

#include <cmath>

namespace semnav::sim {
namespace {

// A depth image whose columns ramp from 0.5 m to 5.5 m.
cv::Mat DepthRamp(int rows, int cols) {
  cv::Mat depth(rows, cols, CV_32FC1);
  for (int v = 0; v < rows; ++v) {
    for (int u = 0; u < cols; ++u) depth.at<float>(v, u) = 0.5f + 5.0f * static_cast<float>(u) / static_cast<float>(cols - 1);
  }
  return depth;
}

TEST(DepthNoiseTest, QuantisesInverseDepthToTheDisparityGrid) {
  DepthNoiseOptions options;
  options.sigma_constant = 0.0;
  options.sigma_quadratic = 0.0;
  options.hole_probability = 0.0;
  options.edge_hole_probability = 0.0;
  const cv::Mat ideal = DepthRamp(4, 500);
  cv::Mat depth = ideal.clone();
  std::mt19937_64 rng(7);
  ApplyDepthNoise(options, 0.3, 6.0, depth, rng);
  int distinct = 1;
  for (int u = 0; u < depth.cols; ++u) {
    const double z = ideal.at<float>(0, u);
    const double measured = depth.at<float>(0, u);
    // 1/z on the grid of the step, and the depth within half a step (step * z^2 / 2) of the truth.
    const double steps = 1.0 / (measured * options.disparity_step);
    EXPECT_NEAR(steps, std::round(steps), 2e-3) << "z " << z;
    EXPECT_LE(std::abs(measured - z), 0.5 * options.disparity_step * z * z * 1.01 + 1e-6) << "z " << z;
    if (u > 0 && measured != depth.at<float>(0, u - 1)) ++distinct;
  }
  // 0.5-5.5 m spans 1/0.5 - 1/5.5 = 1.82 / m of inverse depth: about 638 steps of 2.85e-3 / m, far
  // more than 500 pixels near, far fewer per metre far away. Count levels in the far half alone.
  int far_levels = 1;
  for (int u = 251; u < depth.cols; ++u) far_levels += depth.at<float>(0, u) != depth.at<float>(0, u - 1);
  const double far_expected = (1.0 / ideal.at<float>(0, 250) - 1.0 / ideal.at<float>(0, 499)) / options.disparity_step;
  EXPECT_NEAR(far_levels, far_expected, 2.0);
  EXPECT_GT(distinct, far_levels);
}

TEST(DepthNoiseTest, AxialNoiseAndHolesFollowTheirOptions) {
  DepthNoiseOptions options;
  options.disparity_step = 0.0;  // the Gaussian part alone
  options.hole_probability = 0.05;
  const float z = 2.4f;
  cv::Mat depth(200, 200, CV_32FC1, cv::Scalar(z));
  std::mt19937_64 rng(3);
  ApplyDepthNoise(options, 0.3, 6.0, depth, rng);
  double sum = 0.0, sum2 = 0.0;
  int holes = 0, valid = 0;
  for (int v = 0; v < depth.rows; ++v) {
    for (int u = 0; u < depth.cols; ++u) {
      const double d = depth.at<float>(v, u);
      if (d == 0.0) {
        ++holes;
        continue;
      }
      ++valid;
      sum += d - z;
      sum2 += (d - z) * (d - z);
    }
  }
  const double sigma = options.sigma_constant + options.sigma_quadratic * (z - 0.4) * (z - 0.4);
  EXPECT_NEAR(sum / valid, 0.0, 3.0 * sigma / std::sqrt(valid));
  EXPECT_NEAR(std::sqrt(sum2 / valid), sigma, 0.03 * sigma);
  EXPECT_NEAR(static_cast<double>(holes) / depth.total(), options.hole_probability, 0.005);
}

TEST(DepthNoiseTest, OutOfRangeDepthBecomesAHole) {
  cv::Mat depth = (cv::Mat_<float>(1, 3) << 0.1f, 3.0f, 9.0f);
  std::mt19937_64 rng(1);
  DepthNoiseOptions options;
  options.hole_probability = 0.0;
  options.edge_hole_probability = 0.0;  // the in-range pixel sits on a discontinuity
  ApplyDepthNoise(options, 0.3, 6.0, depth, rng);
  EXPECT_EQ(depth.at<float>(0, 0), 0.0f);
  EXPECT_NEAR(depth.at<float>(0, 1), 3.0f, 0.05f);
  EXPECT_EQ(depth.at<float>(0, 2), 0.0f);
}

TEST(DepthNoiseTest, NegativeStepIsRejected) {
  DepthNoiseOptions options;
  options.disparity_step = -1e-3;
  EXPECT_FALSE(options.Validate().ok());
  EXPECT_TRUE(DepthNoiseOptions{}.Validate().ok());
}

}  // namespace
}  // namespace semnav::sim
