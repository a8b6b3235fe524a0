#pragma once

// Sensor noise models on top of the ideal ray casts of Scene.

#include <opencv2/core.hpp>
#include <random>

#include "semnav/core/error.h"
#include "semnav/core/pose2.h"
#include "semnav/messages/laser_scan.h"
#include "semnav/sim/scene.h"
#include "semnav/sim/world.h"

namespace semnav::sim {

struct LaserNoiseOptions {
  double range_sigma = 0.01;             // m, Gaussian noise of every return
  double range_sigma_per_metre = 0.002;  // extra sigma per metre of range
  double dropout_probability = 0.005;    // a beam that returns nothing (written as max_range)
  Status Validate() const;
};

// A scan of the world from the robot at T_world_base: readings beyond max_range and dropouts are
// "no return" = max_range (CARMEN / sensor_msgs convention), every other reading gets Gaussian noise.
msg::LaserScan SimulateLaserScan(const Scene& scene, const LaserSpec& laser, const LaserNoiseOptions& noise,
                                 const Pose2& T_world_base, Time stamp, std::mt19937_64& rng);

// Kinect-like depth noise: axial sigma(z) = a + b (z - 0.4)^2 (Nguyen, Izadi, Lovell 2012, the
// structured-light model), readings outside [min_depth, max_depth] removed, random holes, and holes
// along depth discontinuities (the shadow edges structured light has), then the disparity
// quantisation of a structured-light sensor: depth is triangulated from a disparity measured in
// fixed sub-pixel steps, so 1/z takes values on a grid and the depth resolution is
// disparity_step * z^2 (Khoshelham & Elberink 2012: 2.85e-3 / m for the Kinect, i.e. 3 mm at
// 1 m and 7 cm at 5 m; the staircase every real TUM depth image shows).
struct DepthNoiseOptions {
  double sigma_constant = 0.0012;       // a, m
  double sigma_quadratic = 0.0019;      // b, 1/m
  double hole_probability = 0.01;       // random missing pixels
  double edge_jump = 0.15;              // m: a neighbour this much farther marks a discontinuity
  double edge_hole_probability = 0.5;   // holes on discontinuity pixels
  double disparity_step = 2.85e-3;      // 1/m, step of the inverse depth; 0 = no quantisation
  Status Validate() const;
};

void ApplyDepthNoise(const DepthNoiseOptions& options, double min_depth, double max_depth, cv::Mat& depth,
                     std::mt19937_64& rng);

}  // namespace semnav::sim
