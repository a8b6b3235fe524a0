#pragma once

// State of GraphSlam (graph_slam.h), shared by graph_slam.cc (front end, bookkeeping) and
// graph_slam_loops.cc (loop closure search and optimisation).

#include <deque>
#include <memory>
#include <vector>

#include "semnav/slam/graph_slam.h"
#include "semnav/slam/internal/submap.h"
#include "semnav/slam/pose_graph.h"

namespace semnav::slam {

struct GraphSlam::Impl {
  explicit Impl(const GraphSlamOptions& o);

  struct Node {
    int vertex = 0;           // pose graph vertex
    Pose2 local;              // front-end pose (local frame)
    double path_length = 0;   // m travelled (front end) up to this node
    msg::LaserScan scan;      // kept for the output map
  };
  struct SubmapEntry {
    std::unique_ptr<internal::Submap> submap;
    int vertex = 0;            // pose graph vertex of the anchor
    double path_length = 0;    // at the anchor
    int first_node = 0;
    std::uint64_t last_used = 0;
    int last_closure_node = -1000000;
  };
  struct ScanRecord {
    int node = -1;  // reference node (the last node at or before the scan)
    Pose2 local;
  };

  GraphSlamOptions options;
  internal::SubmapOptions submap_options;
  PoseGraph graph;
  std::vector<Node> nodes;
  std::vector<SubmapEntry> submaps;
  std::deque<int> active;  // indices into submaps, oldest first (the matching target)
  std::vector<ScanRecord> scans;
  Pose2 last_local;
  Pose2 last_increment;      // local motion of the previous scan (constant-velocity prediction)
  // The local pose and odometry of the last scan whose odometry differed from its predecessor's:
  // odometry that stalls for a few scans and then jumps (MIT CSAIL) is applied from there, so the
  // jump is not counted on top of the motion the matcher already tracked during the stall.
  Pose2 anchor_local;
  Pose2 anchor_odometry;
  double path_length = 0.0;
  double last_closure_path_length = 0.0;
  int nodes_since_optimization = 0;
  int closures_since_optimization = 0;
  std::uint64_t use_clock = 0;

  // `guessed`: the prediction is a constant-velocity guess (stalled odometry), so its prior is weak.
  Pose2 MatchFrontEnd(const std::vector<Eigen::Vector2d>& points, const Pose2& predicted, bool guessed,
                      GraphSlamStats* stats);
  void AddNode(const msg::LaserScan& scan, const Pose2& local, GraphSlamStats* stats);
  void SearchLoopClosures(int node, const std::vector<Eigen::Vector2d>& points, GraphSlamStats* stats);
  void Optimize(int iterations, GraphSlamStats* stats);
  void TrimPyramidCache();
  // Current global estimate of a node / submap anchor.
  const Pose2& NodeGlobal(int node) const { return graph.pose(nodes[static_cast<std::size_t>(node)].vertex); }
};

}  // namespace semnav::slam
