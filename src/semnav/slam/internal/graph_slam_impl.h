#pragma once

// State of GraphSlam (graph_slam.h), shared by graph_slam.cc (front end, bookkeeping) and
// graph_slam_loops.cc (loop closure search and optimisation).

#include <deque>
#include <memory>
#include <utility>
#include <vector>

#include "semnav/slam/graph_slam.h"
#include "semnav/slam/internal/submap.h"
#include "semnav/slam/pose_graph.h"

namespace semnav::slam {

// `information` rescaled so that its best constrained translation direction gets translation_weight,
// rotation capped at rotation_weight, plus 1% of diag(translation_weight, translation_weight,
// rotation_weight) as a floor (graph_slam_loops.cc); the fixed diagonal when `information` is not usable.
Eigen::Matrix3d NormalisedInformation(const Eigen::Matrix3d& information, double translation_weight,
                                      double rotation_weight);

// Information of an odometry edge with increment `increment` (graph_slam.h, odometry_edges).
Eigen::Matrix3d OdometryInformation(const Pose2& increment, const GraphSlamOptions& options);

// Per vertex (neighbour, path cost) lists of an undirected graph.
using PathLinks = std::vector<std::vector<std::pair<int, double>>>;
// Shortest path length from `source` to every vertex (Dijkstra), +inf beyond `max_distance`.
std::vector<double> ShortestPathLengths(const PathLinks& links, int source, double max_distance);

struct GraphSlam::Impl {
  explicit Impl(const GraphSlamOptions& o);

  struct Node {
    int vertex = 0;           // pose graph vertex
    Pose2 local;              // front-end pose (local frame)
    Pose2 odometry;           // raw odometry of the node's scan
    bool odometry_fresh = false;  // false: the odometry had stalled (the pose was a guess)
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
  PathLinks links;  // per vertex: (neighbour, path cost) of every graph edge, for loop windows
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
  bool finished = false;  // Finish() ran: the submaps are freed

  // `guessed`: the prediction is a constant-velocity guess (stalled odometry), so its prior is weak.
  ScanMatchResult MatchFrontEnd(const std::vector<Eigen::Vector2d>& points, const Pose2& predicted, bool guessed,
                                GraphSlamStats* stats);
  // A new node at front-end pose `local`; `scan_information`: the front-end match's (scan term only).
  struct NodeInput {
    Pose2 local;
    Pose2 odometry;
    bool odometry_fresh = false;
    Eigen::Matrix3d scan_information = Eigen::Matrix3d::Identity();
  };
  void AddNode(const msg::LaserScan& scan, const NodeInput& input, GraphSlamStats* stats);
  Eigen::Matrix3d IntraInformation(const Eigen::Matrix3d& scan_information) const;
  void AddOdometryEdge(const Node& from, const Node& to);
  void SearchLoopClosures(int node, const std::vector<Eigen::Vector2d>& points, GraphSlamStats* stats);
  // The search window for a node against `entry`; `distances`: ShortestPathLengths from the node.
  CorrelativeSearchOptions LoopSearchOptions(const SubmapEntry& entry, const std::vector<double>& distances) const;
  void Optimize(int iterations, GraphSlamStats* stats);
  // Adds a pose graph edge; `path_cost` (m) is what the edge adds to the path length between its
  // vertices (ShortestPathLengths; 0 for loop closures).
  void AddGraphEdge(const PoseGraphEdge& edge, double path_cost);
  void TrimPyramidCache();
  // Current global estimate of a node / submap anchor.
  const Pose2& NodeGlobal(int node) const { return graph.pose(nodes[static_cast<std::size_t>(node)].vertex); }
};

}  // namespace semnav::slam
