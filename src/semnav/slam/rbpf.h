#pragma once

// Rao-Blackwellized particle filter SLAM with GMapping's improved proposal (Grisetti, Stachniss,
// Burgard 2007, "Improved techniques for grid mapping with Rao-Blackwellized particle filters";
// seed 000 §2.3 eq. 6-7):
//  * each particle i carries a trajectory and its own occupancy map m^(i) (eq. 6 factorisation);
//  * proposal (eq. 7): sample around the mode of p(z_t | m^(i), x_t) p(x_t | x^(i)_{t-1}, u_{t-1}),
//    found by scan matching from the motion-model prediction; the Gaussian (mean mu, covariance
//    Sigma) is fitted from K poses evaluated around the mode (Grisetti 2007 eq. 12-14 / 15-16);
//  * weight update w^(i) *= eta^(i) = sum_k p(z_t | m, x_k) p(x_k | x_{t-1}, u) (eq. 18), the motion term a
//    Gaussian around the noise-free prediction (well-posed for turns on the spot, unlike table 5.5);
//  * resampling only when N_eff = 1 / sum w^2 drops below a threshold (eq. 19);
//  * updates only after the robot moved linear_update metres or turned angular_update radians;
//  * deterministic for a given seed.
// Maps are frugal: a particle's map is a table of 32 x 32 cell tiles held by shared pointers;
// resampling copies only the table, and a tile is copied the first time a particle writes to it
// while another particle still shares it (copy-on-write).
//
// Known limit (aces; seeds 1-10 and 42: 9 close the big loop at 0.041-0.054 m, seeds 9 and 42 do not,
// 0.146 / 0.195 m). The filter cannot correct past poses, and heading error picked up in feature-poor
// stretches stays. Seed 42, the final best particle's ancestry against the graph-mode trajectory: at
// scans 2744-2751 (corridor at x = -38.4, y = 17-19 m, each scan seeing ~4 m of wall) the whole
// population's heading moves from +0.0 to +6.5 deg (median), because every particle's own map
// prefers it: the best score over translations is flat from -2 to +5.5 deg of heading and peaks at
// +5 (untempered -241 against -255 at 0), and where it is flat the climb keeps the heading of the
// motion draw (2.9 deg sd per 0.5 m; aces' odometry is good to 0.8 deg rms per update there). The
// position error then grows to 2-5 m and the revisit near scan 4200 is out of the matcher's reach.
// Every variant tried broke more seeds than this one (2 of 11 above GMapping's 0.0593 m). Over seeds
// 1-10 + 42: a second climb from the prediction for draws > 0.1 rad off, start-draw noise x0.5 or
// x1.5, sigma 0.1, likelihood_gain 15, resample_threshold 0.3, search steps 0.1 m / 0.1 rad (4-9 of 11
// broken). Over fewer seeds: the motion term in the climb's objective (seeds 1-5 and 42: 0.060-0.124 m,
// also with aces-fitted alphas), alpha2 0.003 (seeds 1-5, 9, 42: 5 of 7 above 0.0593), a second climb
// from the prediction always (seed 42 0.042 m, seed 1 0.212), likelihood_skip 1 (seeds 42, 1, 3).

#include <cstdint>
#include <memory>
#include <vector>

#include "semnav/core/error.h"
#include "semnav/core/pose2.h"
#include "semnav/grid/occupancy_grid.h"
#include "semnav/grid/scan_insertion.h"
#include "semnav/messages/laser_scan.h"
#include "semnav/slam/motion_model.h"

namespace semnav::slam {

struct RbpfOptions {
  int particles = 30;
  double resolution = 0.05;          // m
  double max_range = 30.0;           // m, returns beyond are ignored
  double linear_update = 0.5;        // m travelled between filter updates
  double angular_update = 0.25;      // rad turned between filter updates
  double resample_threshold = 0.5;   // resample when N_eff < threshold * particles
  OdometryMotionModelOptions motion{0.05, 0.01, 0.05, 0.01, 1e-3, 1e-3};
  double sigma = 0.05;               // m, beam endpoint model of the likelihood (GMapping's sigma)
  double likelihood_skip = 2;        // use every n-th beam in the likelihood (GMapping's lskip + 1)
  // Temperature of the scan log-likelihood in the weights (GMapping's ogain; GMapping's normalisation
  // effectively divides by ogain * particles = 90). 10 instead of 3: with 3, N_eff fell below the
  // threshold at almost every update and the particle set collapsed (measured on intel, aces and
  // mit-csail; see benchmarks/slam_benchmark.sh).
  double likelihood_gain = 10.0;
  // Scan matcher (hill climbing of GMapping's optimize()): initial step and refinements.
  double search_linear_step = 0.05;  // m
  double search_angular_step = 0.05; // rad
  int search_refinements = 5;
  // Proposal: poses evaluated around the mode to fit the Gaussian (grid of +-k steps).
  double proposal_linear_delta = 0.02;   // m
  double proposal_angular_delta = 0.01;  // rad
  // Start each particle's scan match from a motion-model sample (GMapping's drawFromMotion) instead
  // of the noise-free prediction x'_t of the paper (§IV): particles that share a pose after
  // resampling then reach different modes where the likelihood is ambiguous, the diversity a loop
  // closure needs. Together with the untempered proposal covariance (rbpf.cc), mean over seeds 1, 2
  // and 42, before (off, tempered covariance) -> after: intel 0.085 -> 0.041 m, mit-csail 0.054 ->
  // 0.048 m, aces 0.218 -> 0.099 m (aces seeds 1-8: 0.047-0.059 m; seed 42 still breaks the loop,
  // 0.201 m). GMapping on this machine: 0.070 / 0.048 / 0.059 m.
  bool sample_motion_before_matching = true;
  std::uint64_t seed = 42;
  grid::OccupancyGridOptions map;
  grid::ScanInsertionOptions insertion;

  Status Validate() const;
};

struct RbpfStats {
  int scans = 0;
  int updates = 0;
  int resamplings = 0;
  int particles = 0;
  std::size_t live_tiles = 0;    // distinct tiles alive over all particles
  std::size_t tile_bytes = 0;
  std::size_t peak_tile_bytes = 0;
};

class Rbpf {
 public:
  explicit Rbpf(const RbpfOptions& options);
  ~Rbpf();
  Rbpf(const Rbpf&) = delete;
  Rbpf& operator=(const Rbpf&) = delete;

  void AddScan(const msg::LaserScan& scan, const Pose2& odometry);
  void Finish();
  // The best particle's trajectory: its pose at every update; the scans in between get the raw
  // odometry carried from the updates on both sides, blended (internal/update_blend.h).
  std::vector<Pose2> Trajectory() const;
  // The best particle's map.
  grid::OccupancyGrid BuildMap() const;
  msg::OccupancyGrid BuildMapMessage() const { return BuildMap().ToMessage(); }
  const RbpfStats& stats() const { return stats_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  RbpfStats stats_;
};

}  // namespace semnav::slam
