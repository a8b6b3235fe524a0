// Loop closure search and pose graph optimisation of GraphSlam (graph_slam.h).

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>

#include "semnav/slam/internal/graph_slam_impl.h"
#include "semnav/slam/scan_points.h"

namespace semnav::slam {

Eigen::Matrix3d NormalisedInformation(const Eigen::Matrix3d& information, double translation_weight,
                                      double rotation_weight) {
  const Eigen::Matrix3d fixed = Eigen::Vector3d(translation_weight, translation_weight, rotation_weight).asDiagonal();
  if (!information.allFinite()) return fixed;
  Eigen::Matrix3d info = information;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> translation(info.topLeftCorner<2, 2>());
  const double top = translation.eigenvalues().maxCoeff();
  if (!(top > 0.0)) return fixed;
  info *= translation_weight / top;
  if (info(2, 2) > rotation_weight) {
    const double s = std::sqrt(rotation_weight / info(2, 2));  // D info D, D = diag(1, 1, s): stays SPD
    info.row(2) *= s;
    info.col(2) *= s;
  }
  info += 0.01 * fixed;
  return info;
}

std::vector<double> ShortestPathLengths(const PathLinks& links, int source, double max_distance) {
  std::vector<double> distance(links.size(), std::numeric_limits<double>::infinity());
  if (source < 0 || static_cast<std::size_t>(source) >= links.size()) return distance;
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
  distance[static_cast<std::size_t>(source)] = 0.0;
  queue.emplace(0.0, source);
  while (!queue.empty()) {
    const auto [d, v] = queue.top();
    queue.pop();
    if (d > distance[static_cast<std::size_t>(v)]) continue;
    for (const auto& [w, cost] : links[static_cast<std::size_t>(v)]) {
      const double dw = d + cost;
      if (dw < distance[static_cast<std::size_t>(w)] && dw <= max_distance) {
        distance[static_cast<std::size_t>(w)] = dw;
        queue.emplace(dw, w);
      }
    }
  }
  return distance;
}

namespace {

// Information matrix of a loop closure from the scan matcher's covariance (Gauss-Newton
// sigma^2 (J^T J)^-1 at the optimum, scan_matcher.h). Its shape says what the scan constrains: in a
// corridor the direction along it is weak, and a closure must not pin it. Its scale is overconfident
// (errors of neighbouring beams are correlated, and the map is not the truth), so it is normalised
// (NormalisedInformation).
Eigen::Matrix3d LoopInformation(const Eigen::Matrix3d& covariance, const GraphSlamOptions& o) {
  if (!o.loop_information_from_covariance || !covariance.allFinite()) {
    return Eigen::Vector3d(o.loop_translation_weight, o.loop_translation_weight, o.loop_rotation_weight).asDiagonal();
  }
  return NormalisedInformation(covariance.inverse(), o.loop_translation_weight, o.loop_rotation_weight);
}

}  // namespace

CorrelativeSearchOptions GraphSlam::Impl::LoopSearchOptions(const SubmapEntry& entry,
                                                           const std::vector<double>& distances) const {
  // The pose uncertainty relative to this submap grows with the path travelled since the robot was
  // last tied to it: through the graph (loop_window_from_graph_distance), or since the submap itself
  // or the last loop closure to any submap.
  const double since_submap = path_length - entry.path_length;
  const std::size_t v = static_cast<std::size_t>(entry.vertex);
  const double travelled =
      options.loop_window_from_graph_distance
          ? std::min(v < distances.size() ? distances[v] : std::numeric_limits<double>::infinity(), since_submap)
          : std::max(0.0, std::min(since_submap, path_length - last_closure_path_length));
  CorrelativeSearchOptions search;
  search.linear_window = std::min(options.loop_max_linear_window,
                                  options.loop_base_linear_window + options.loop_linear_window_per_m * travelled);
  search.angular_window = std::min(options.loop_max_angular_window,
                                   options.loop_base_angular_window + options.loop_angular_window_per_m * travelled);
  // Hess et al. eq. 7 with the range capped at 10 m: finer steps cost time and gain nothing after
  // the Gauss-Newton refinement.
  search.angular_step = std::acos(1.0 - options.resolution * options.resolution / (2.0 * 10.0 * 10.0));
  search.min_score = options.loop_min_score;
  return search;
}

void GraphSlam::Impl::SearchLoopClosures(int node, const std::vector<Eigen::Vector2d>& points, GraphSlamStats* stats) {
  if (points.size() < 20) return;
  const std::vector<Eigen::Vector2d> sparse = ThinPoints(points, options.loop_point_spacing);
  const Pose2 node_global = NodeGlobal(node);
  // Candidate submaps, nearest first.
  std::vector<std::pair<double, std::size_t>> candidates;
  for (std::size_t s = 0; s < submaps.size(); ++s) {
    const SubmapEntry& entry = submaps[s];
    if (!entry.submap->finished() || entry.submap->field().empty()) continue;
    if (node - entry.last_closure_node < options.loop_submap_cooldown_nodes) continue;
    const double d = (graph.pose(entry.vertex).translation() - node_global.translation()).norm();
    if (d <= options.loop_max_distance) candidates.emplace_back(d, s);
  }
  std::sort(candidates.begin(), candidates.end());
  if (static_cast<int>(candidates.size()) > options.loop_max_searches_per_node) {
    candidates.resize(static_cast<std::size_t>(options.loop_max_searches_per_node));
  }
  // Path length through the graph to each candidate: the drift relative to a submap grows with the
  // path since the robot was last tied to it, directly or through closures to other submaps.
  std::vector<double> distances;
  if (options.loop_window_from_graph_distance && !candidates.empty()) {
    const double cap = (options.loop_max_linear_window - options.loop_base_linear_window) /
                       std::max(options.loop_linear_window_per_m, 1e-9);
    distances = ShortestPathLengths(links, nodes[static_cast<std::size_t>(node)].vertex, cap);
  }
  int closures = 0;
  for (const auto& [distance, s] : candidates) {
    if (closures >= options.loop_max_closures_per_node) break;
    SubmapEntry& entry = submaps[s];
    const Pose2& submap_global = graph.pose(entry.vertex);
    const CorrelativeSearchOptions search = LoopSearchOptions(entry, distances);
    // The node's pose in the submap's (local-frame) coordinates, from the current global estimate.
    const Pose2 center = entry.submap->anchor() * submap_global.between(node_global);
    entry.last_used = ++use_clock;
    ++stats->loop_searches;
    const auto match = CorrelativeScanMatch(entry.submap->Pyramid(options.pyramid_levels), sparse, center, search);
    if (!match) continue;
    RefineOptions refine = options.front_end;
    const ScanMatchResult refined = RefineScanMatch(entry.submap->field(), points, match->pose, std::nullopt, refine);
    if (refined.score < options.loop_refined_min_score) continue;
    const Eigen::Matrix3d info = LoopInformation(refined.covariance, options);
    AddGraphEdge({entry.vertex, nodes[static_cast<std::size_t>(node)].vertex,
                  entry.submap->anchor().between(refined.pose), info, options.loop_huber_delta},
                 0.0);
    ++stats->loop_closures;
    ++closures_since_optimization;
    ++closures;
    entry.last_closure_node = node;
  }
  if (closures > 0) last_closure_path_length = path_length;
  TrimPyramidCache();
}

void GraphSlam::Impl::TrimPyramidCache() {
  std::size_t total = 0;
  std::vector<std::size_t> cached;
  for (std::size_t s = 0; s < submaps.size(); ++s) {
    if (submaps[s].submap->has_pyramid()) {
      total += submaps[s].submap->MemoryBytes();
      cached.push_back(s);
    }
  }
  if (total <= options.pyramid_cache_bytes) return;
  std::sort(cached.begin(), cached.end(),
            [this](std::size_t a, std::size_t b) { return submaps[a].last_used < submaps[b].last_used; });
  for (std::size_t s : cached) {
    if (total <= options.pyramid_cache_bytes * 3 / 4) break;
    const std::size_t before = submaps[s].submap->MemoryBytes();
    submaps[s].submap->DropPyramid();
    total -= before - submaps[s].submap->MemoryBytes();
  }
}

void GraphSlam::Impl::AddGraphEdge(const PoseGraphEdge& edge, double path_cost) {
  graph.AddEdge(edge);
  links.resize(static_cast<std::size_t>(graph.num_vertices()));
  links[static_cast<std::size_t>(edge.a)].emplace_back(edge.b, path_cost);
  links[static_cast<std::size_t>(edge.b)].emplace_back(edge.a, path_cost);
}

void GraphSlam::Impl::Optimize(int iterations, GraphSlamStats* stats) {
  PoseGraphOptimizeOptions o;
  o.max_iterations = iterations;
  graph.Optimize(o);
  nodes_since_optimization = 0;
  closures_since_optimization = 0;
  ++stats->optimizations;
}

}  // namespace semnav::slam
