#pragma once

// Graph SLAM with submaps and scan-matching loop closures: semnav's default SLAM mode, which goes
// beyond GMapping by closing loops explicitly (Hess et al. 2016 "Real-time loop closure in 2D LIDAR
// SLAM"; Grisetti et al. 2010 "A tutorial on graph-based SLAM").
//
//  * Front end: every scan is matched (Gauss-Newton on the likelihood field, with a prior towards
//    the odometry prediction; a small correlative search rescues poor matches) against the older of
//    two active submaps, in a drifting "local" frame. Scans that moved far enough since the last
//    node become nodes and are inserted into both active submaps; a submap is finished after
//    2 * scans_per_submap nodes.
//  * Back end: a pose graph of submap anchors and nodes. Edges: node -> next node and submap ->
//    node from the front end; loop closures from branch-and-bound matching of a node against every
//    finished submap near it (window growing with the distance travelled since the last closure),
//    with a Huber kernel. Solved by sparse Gauss-Newton (pose_graph.h) every few nodes.
//  * Output: a pose for every scan (its front-end pose carried by its node's correction) and an
//    occupancy grid ray-cast from the node scans at their optimised poses.

#include <memory>
#include <vector>

#include "semnav/core/error.h"
#include "semnav/core/pose2.h"
#include "semnav/grid/occupancy_grid.h"
#include "semnav/grid/scan_insertion.h"
#include "semnav/messages/laser_scan.h"
#include "semnav/messages/occupancy_grid.h"
#include "semnav/slam/likelihood_field.h"
#include "semnav/slam/pose_graph.h"
#include "semnav/slam/scan_matcher.h"

namespace semnav::slam {

struct GraphSlamOptions {
  double resolution = 0.05;        // m, submaps and the output map
  double max_range = 30.0;         // m: returns beyond are not used (noisy at grazing angles)
  LikelihoodFieldOptions field;    // sigma / cut-off of the matching fields
  // The active submaps' fields (the front end's targets) weight each occupied cell's kernel by its
  // occupancy probability (internal/submap.h). Its effect is measured in benchmarks/slam_benchmark.sh
  // (the real logs: intel 0.0197 -> 0.0182 m, aces 0.0378 -> 0.0360, mit-csail 0.0296 -> 0.0280) and
  // benchmarks/slam_registration_benchmark.cc (one registration from an offset: 0.146 -> 0.121 deg).
  // Finished submaps keep the exact distance transform of their final occupancy (weighting them too
  // changed nothing measurable).
  bool front_end_field_by_occupancy = true;
  // Every field (active and finished submaps) centres each occupied cell's kernel on the mean of the
  // hits that fell into it instead of on the cell centre: the surface is not quantised to the cells
  // (internal/submap.h). Measured in benchmarks/slam_benchmark.sh (intel 0.0183 -> 0.0176 m, aces
  // 0.0357 -> 0.0349, mit-csail 0.0290 -> 0.0276) and slam_registration_benchmark.cc (one
  // registration: 11.7 -> 8.9 mm, 0.123 -> 0.111 deg on seed 1).
  bool sub_cell_field = true;
  // Front end.
  // Gauss-Newton; prior weights towards the odometry prediction. The prior matters where the scan
  // alone is degenerate (long corridors: nothing constrains the pose along them), so it is an order
  // of magnitude above the generic RefineOptions default.
  // A prior stiffer across the predicted heading than along it (RefineOptions::lateral_weight, YAML
  // front_end_lateral_weight) is chaotic on aces (30 / 40 / 80 / 160 per m: 0.0376 / 0.0342 / 0.0354 /
  // 0.0400 m, the along-track error grows with it) and worse on intel beyond 40: off.
  RefineOptions front_end{20, 1e-5, 20.0, 20.0};
  // Prior weights are scaled by this when the prediction is only a guess: odometry that stalled
  // (constant-velocity extrapolation) or the discrete pose of a rescue search.
  double guessed_prior_scale = 0.1;
  // Scan points closer than this to the previously kept one are dropped before front-end matching
  // (evens out the dense near-range returns); 0 keeps all.
  double front_end_point_spacing = 0.0;  // m
  double rescue_score = 0.5;           // below this mean field value the front end also runs a search
  double rescue_linear_window = 0.6;   // m, +- window of the rescue search
  double rescue_angular_window = 0.35; // rad
  // A scan becomes a node when it moved this far from the previous node (either threshold).
  double node_min_distance = 0.15;  // m
  double node_min_angle = 0.10;     // rad
  int scans_per_submap = 35;        // nodes between submap starts; each submap holds twice as many
  // Pose graph.
  double intra_translation_weight = 1e4;  // information of front-end edges (1 / m^2)
  double intra_rotation_weight = 1e4;     // (1 / rad^2)
  double loop_translation_weight = 1e4;
  double loop_rotation_weight = 1e4;
  double loop_huber_delta = 3.0;      // Mahalanobis norm where the Huber kernel turns linear
  // Front-end edges (submap -> node, previous node -> node) shaped by the front-end match's own
  // information (scan term only, without the odometry prior; normalised like loop closures below:
  // the best constrained translation direction gets intra_translation_weight), instead of the fixed
  // diagonal, so that in a corridor they leave the pose along it to the odometry edges. Off: neutral
  // to slightly worse (benchmarks/slam_benchmark.sh: intel 0.0176 -> 0.0177 m, aces 0.0349 ->
  // 0.0349, mit-csail 0.0276; with odometry edges aces 0.0346 instead of 0.0343).
  bool intra_information_from_scan = false;
  // Odometry edges between consecutive nodes (Cartographer's odometry constraints in the global
  // optimisation): measurement = the raw odometry increment, standard deviations
  //   along (x of the earlier node) = odometry_min_translation_sigma + odometry_translation_noise * d,
  //   across (y)                     = odometry_min_translation_sigma + odometry_lateral_noise * d,
  //   theta                          = odometry_min_rotation_sigma + odometry_rotation_noise * |dtheta|
  //                                    + odometry_rotation_per_m * d,
  // d = the odometry's translation, with a Huber kernel (wheel slip). Not added where either node's
  // odometry stalled (a constant-velocity guess, MIT CSAIL's FLASER poses). The rotation noise is loose
  // on purpose: the scans fix rotation far better than intel's wheels (with 0.05 rad/rad, 0.02 rad/m
  // and 0.005 rad the relations' rotation error grew from 0.294 to 0.344 deg on intel, 0.325 to 0.430
  // on mit-csail). Measured over five runs each (the defaults and node_min_distance 0.14 / 0.16,
  // scans_per_submap 33 / 37, to average over the logs' chaos), mean relations error before -> after:
  // intel 0.0176 -> 0.0173 m (better in 5 of 5), aces 0.0366 -> 0.0356 (4 of 5), mit-csail 0.0280 ->
  // 0.0281; simulator seeds 1-8 unchanged (after-fit mean 0.0267 m).
  bool odometry_edges = true;
  double odometry_translation_noise = 0.05;       // m per m
  double odometry_lateral_noise = 0.02;           // m per m (a differential drive cannot move sideways)
  double odometry_rotation_noise = 0.3;           // rad per rad
  double odometry_rotation_per_m = 0.1;           // rad per m
  double odometry_min_translation_sigma = 0.005;  // m
  double odometry_min_rotation_sigma = 0.02;      // rad
  double odometry_huber_delta = 3.0;
  // Loop-closure information shaped by the scan matcher's covariance (scaled to the weights above),
  // instead of the fixed diagonal of the weights. Off: neutral on the benchmark logs (+-0.0001 m) and
  // worse on the simulator demo log (0.26 vs < 0.2 m).
  bool loop_information_from_covariance = false;
  int optimize_every_n_nodes = 100;
  int optimize_iterations = 3;
  int final_optimize_iterations = 20;
  // Loop closure.
  int loop_closure_every_n_nodes = 5;  // a node is searched against old submaps every n nodes
  double loop_max_distance = 12.0;     // m between the node and a submap's anchor
  // After a closure to a submap, that submap is not searched again for this many nodes: the new
  // constraint would mostly repeat the information of the last one.
  int loop_submap_cooldown_nodes = 10;
  int loop_max_closures_per_node = 3;
  int loop_max_searches_per_node = 6;   // the nearest candidate submaps only
  double loop_min_score = 0.6;         // mean field value at the best discrete pose
  double loop_refined_min_score = 0.6; // after Gauss-Newton refinement
  double loop_base_linear_window = 0.6;    // m
  double loop_linear_window_per_m = 0.04;  // growth with the distance travelled since the last closure
  // The distance the windows grow with, per candidate submap: the shortest path through the pose
  // graph from the node to the submap (front-end and odometry edges cost the distance they span, loop
  // closures nothing), i.e. the path since the robot was last tied to that submap. Off: the path since
  // the last closure to any submap, which after closures to recent submaps gives a big loop's start
  // the small window of a fresh revisit.
  // On aces this is the revisit of the start after the big loop (870-945 s): with the old window the
  // drift there (~1.3 m) was at or beyond the window, so whether the loop closed depended on chance
  // (aces 0.0349-0.0388 m over five jittered runs, three of them with the loop open, std 0.048); with
  // it 0.0349-0.0360, mean 0.0354 (and with odometry edges 0.0343-0.0356, mean 0.0349); intel,
  // mit-csail and the simulator seeds unchanged.
  bool loop_window_from_graph_distance = true;
  double loop_max_linear_window = 8.0;     // m
  double loop_base_angular_window = 0.12;  // rad
  double loop_angular_window_per_m = 0.004;
  double loop_max_angular_window = 0.6;    // rad
  double loop_point_spacing = 0.1;         // m: points are thinned to this for the search
  int pyramid_levels = 5;
  std::size_t pyramid_cache_bytes = std::size_t{12} << 20;
  // Output map.
  grid::OccupancyGridOptions map;
  grid::ScanInsertionOptions insertion;

  Status Validate() const;
};

struct GraphSlamStats {
  int scans = 0;
  int nodes = 0;
  int submaps = 0;
  int loop_closures = 0;
  int loop_searches = 0;
  int rescues = 0;
  int optimizations = 0;
  std::size_t submap_bytes = 0;  // fields, pyramids and active grids at the end
};

class GraphSlam {
 public:
  explicit GraphSlam(const GraphSlamOptions& options);
  ~GraphSlam();
  GraphSlam(const GraphSlam&) = delete;
  GraphSlam& operator=(const GraphSlam&) = delete;

  // Processes one scan with its raw odometry pose T_odom_base_link (laser at the robot centre).
  void AddScan(const msg::LaserScan& scan, const Pose2& odometry);
  // Runs the final optimisation and frees the submaps; call once after the last scan (afterwards
  // only Trajectory(), BuildMap() and stats() are valid).
  void Finish();

  // T_map_base_link of every scan added, in order.
  std::vector<Pose2> Trajectory() const;
  // Occupancy grid from the node scans at their optimised poses, sized once to their footprint.
  grid::OccupancyGrid BuildMap() const;
  // The same map exported (ToMessage()), built tile by tile: never more than one tile of log-odds
  // cells in memory besides the message (a 300 m map at 5 cm is 0.3 GB as a grid, 34 MB as a message).
  msg::OccupancyGrid BuildMapMessage(int tile_cells = 2048) const;
  const GraphSlamStats& stats() const { return stats_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  GraphSlamStats stats_;
};

}  // namespace semnav::slam
