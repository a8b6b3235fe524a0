#include "semnav/slam/graph_slam.h"

#include <spdlog/spdlog.h>

#include <cmath>

#include "semnav/slam/internal/graph_slam_impl.h"
#include "semnav/slam/scan_points.h"

namespace semnav::slam {

Status GraphSlamOptions::Validate() const {
  const auto positive = [](double v, const char* name) -> Status {
    if (!(v > 0.0) || !std::isfinite(v)) {
      return MakeError(ErrorCode::kInvalidArgument, "must be > 0, got " + std::to_string(v)).WithField(name);
    }
    return Status::Ok();
  };
  for (const auto& [v, name] :
       {std::pair{resolution, "resolution"}, std::pair{max_range, "max_range"}, std::pair{field.sigma, "sigma"},
        std::pair{field.max_distance, "field_max_distance"}, std::pair{node_min_distance, "node_min_distance"},
        std::pair{node_min_angle, "node_min_angle"}, std::pair{loop_max_distance, "loop_max_distance"},
        std::pair{loop_base_linear_window, "loop_base_linear_window"},
        std::pair{loop_base_angular_window, "loop_base_angular_window"},
        std::pair{intra_translation_weight, "intra_translation_weight"},
        std::pair{loop_translation_weight, "loop_translation_weight"},
        std::pair{guessed_prior_scale, "guessed_prior_scale"}}) {
    if (Status s = positive(v, name); !s.ok()) return s;
  }
  if (scans_per_submap < 2) return MakeError(ErrorCode::kInvalidArgument, "must be >= 2").WithField("scans_per_submap");
  if (pyramid_levels < 1 || pyramid_levels > 12) {
    return MakeError(ErrorCode::kInvalidArgument, "must be in [1, 12]").WithField("pyramid_levels");
  }
  if (loop_closure_every_n_nodes < 1) {
    return MakeError(ErrorCode::kInvalidArgument, "must be >= 1").WithField("loop_closure_every_n_nodes");
  }
  return map.Validate();
}

GraphSlam::Impl::Impl(const GraphSlamOptions& o) : options(o) {
  submap_options.grid = o.map;
  submap_options.grid.resolution = o.resolution;
  submap_options.insertion = o.insertion;
  submap_options.insertion.max_hit_range = o.max_range;
  submap_options.field = o.field;
  submap_options.field_by_occupancy = o.front_end_field_by_occupancy;
  submap_options.sub_cell_field = o.sub_cell_field;
}

GraphSlam::GraphSlam(const GraphSlamOptions& options) {
  options.Validate().ThrowIfError();
  impl_ = std::make_unique<Impl>(options);
}

GraphSlam::~GraphSlam() = default;

ScanMatchResult GraphSlam::Impl::MatchFrontEnd(const std::vector<Eigen::Vector2d>& points, const Pose2& predicted,
                                               bool guessed, GraphSlamStats* stats) {
  const internal::Submap& target = *submaps[static_cast<std::size_t>(active.front())].submap;
  RefineOptions weak = options.front_end;
  weak.translation_weight *= options.guessed_prior_scale;
  weak.rotation_weight *= options.guessed_prior_scale;
  ScanMatchResult best = RefineScanMatch(target.field(), points, predicted, predicted, guessed ? weak : options.front_end);
  if (best.score >= options.rescue_score) return best;
  // Poor fit: fast turn, wheel slip, or odometry that stalled and then jumped (MIT CSAIL's FLASER
  // poses do this). Branch-and-bound search of a wider window on the active submap, then refine
  // from the best discrete pose with the prior moved there.
  ++stats->rescues;
  const FieldPyramid pyramid(target.field(), 5);
  CorrelativeSearchOptions search;
  search.linear_window = options.rescue_linear_window;
  search.angular_window = options.rescue_angular_window;
  search.angular_step = DegToRad(0.5);
  search.min_score = 0.2;
  const auto coarse = CorrelativeScanMatch(pyramid, ThinPoints(points, options.loop_point_spacing), predicted, search);
  if (!coarse) {
    spdlog::debug("slam: scan {}: front-end score {:.2f}, rescue search found nothing", scans.size(), best.score);
    return best;
  }
  const ScanMatchResult rescued = RefineScanMatch(target.field(), points, coarse->pose, coarse->pose, weak);
  spdlog::debug("slam: scan {}: front-end score {:.2f}, rescued {:.2f} (moved {:.2f} m, {:.1f} deg)", scans.size(),
                best.score, rescued.score, (rescued.pose.translation() - predicted.translation()).norm(),
                RadToDeg(WrapAngle(rescued.pose.theta() - predicted.theta())));
  return rescued.score > best.score ? rescued : best;
}

Eigen::Matrix3d GraphSlam::Impl::IntraInformation(const Eigen::Matrix3d& scan_information) const {
  if (!options.intra_information_from_scan) {
    return Eigen::Vector3d(options.intra_translation_weight, options.intra_translation_weight,
                           options.intra_rotation_weight)
        .asDiagonal();
  }
  return NormalisedInformation(scan_information, options.intra_translation_weight, options.intra_rotation_weight);
}

Eigen::Matrix3d OdometryInformation(const Pose2& increment, const GraphSlamOptions& o) {
  const double d = increment.translation().norm();
  const double sx = o.odometry_min_translation_sigma + o.odometry_translation_noise * d;
  const double sy = o.odometry_min_translation_sigma + o.odometry_lateral_noise * d;
  const double st = o.odometry_min_rotation_sigma + o.odometry_rotation_noise * std::abs(increment.theta()) +
                    o.odometry_rotation_per_m * d;
  return Eigen::Vector3d(1.0 / (sx * sx), 1.0 / (sy * sy), 1.0 / (st * st)).asDiagonal();
}

void GraphSlam::Impl::AddOdometryEdge(const Node& from, const Node& to) {
  const Pose2 z = from.odometry.between(to.odometry);
  AddGraphEdge({from.vertex, to.vertex, z, OdometryInformation(z, options), options.odometry_huber_delta},
               z.translation().norm());
}

void GraphSlam::Impl::AddNode(const msg::LaserScan& scan, const NodeInput& input, GraphSlamStats* stats) {
  const Pose2& local = input.local;
  const int node_index = static_cast<int>(nodes.size());
  Pose2 global = local;
  if (!nodes.empty()) {
    const Node& prev = nodes.back();
    global = NodeGlobal(node_index - 1) * prev.local.between(local);
  }
  Node node;
  node.vertex = graph.AddVertex(global);
  node.local = local;
  node.odometry = input.odometry;
  node.odometry_fresh = input.odometry_fresh;
  node.path_length = path_length;
  node.scan = scan;
  const Eigen::Matrix3d intra = IntraInformation(input.scan_information);
  if (!nodes.empty()) {
    const Pose2 step = nodes.back().local.between(local);
    AddGraphEdge({nodes.back().vertex, node.vertex, step, intra, 0.0}, step.translation().norm());
    if (options.odometry_edges && nodes.back().odometry_fresh && node.odometry_fresh) {
      AddOdometryEdge(nodes.back(), node);
    }
  }
  nodes.push_back(std::move(node));
  ++stats->nodes;
  // Start a new submap every scans_per_submap nodes (the first one at the first node).
  if (active.empty() || submaps[static_cast<std::size_t>(active.back())].submap->num_scans() >= options.scans_per_submap) {
    SubmapEntry entry;
    entry.submap = std::make_unique<internal::Submap>(local, submap_options);
    entry.vertex = graph.AddVertex(global);
    entry.path_length = path_length;
    entry.first_node = node_index;
    submaps.push_back(std::move(entry));
    active.push_back(static_cast<int>(submaps.size()) - 1);
    ++stats->submaps;
  }
  for (int s : active) {
    SubmapEntry& entry = submaps[static_cast<std::size_t>(s)];
    entry.submap->Insert(scan, local);
    const Pose2 in_submap = entry.submap->anchor().between(local);
    AddGraphEdge({entry.vertex, nodes.back().vertex, in_submap, intra, 0.0}, in_submap.translation().norm());
  }
  if (submaps[static_cast<std::size_t>(active.front())].submap->num_scans() >= 2 * options.scans_per_submap) {
    submaps[static_cast<std::size_t>(active.front())].submap->Finish();
    active.pop_front();
  }
}

void GraphSlam::AddScan(const msg::LaserScan& scan, const Pose2& odometry) {
  Impl& m = *impl_;
  SEMNAV_CHECK(!m.finished, "GraphSlam::AddScan after Finish()");
  const std::vector<Eigen::Vector2d> points = ScanPoints(scan, m.options.max_range);
  Impl::ScanRecord record;
  if (m.nodes.empty()) {
    record.local = odometry;
    m.AddNode(scan, {odometry, odometry, true, Eigen::Matrix3d::Zero()}, &stats_);
  } else {
    const bool stalled = odometry.isApprox(m.anchor_odometry, 1e-9);
    const Pose2 predicted =
        stalled ? m.last_local * m.last_increment : m.anchor_local * m.anchor_odometry.between(odometry);
    const std::vector<Eigen::Vector2d> matched =
        m.options.front_end_point_spacing > 0.0 ? ThinPoints(points, m.options.front_end_point_spacing) : points;
    ScanMatchResult match;
    match.pose = predicted;
    match.scan_information.setZero();
    if (matched.size() >= 10) match = m.MatchFrontEnd(matched, predicted, stalled, &stats_);
    record.local = match.pose;
    m.path_length += (record.local.translation() - m.last_local.translation()).norm();
    const Pose2 since_node = m.nodes.back().local.between(record.local);
    if (since_node.translation().norm() >= m.options.node_min_distance ||
        std::abs(since_node.theta()) >= m.options.node_min_angle) {
      m.AddNode(scan, {record.local, odometry, !stalled, match.scan_information}, &stats_);
      const int node = static_cast<int>(m.nodes.size()) - 1;
      if (node % m.options.loop_closure_every_n_nodes == 0) m.SearchLoopClosures(node, points, &stats_);
      if (++m.nodes_since_optimization >= m.options.optimize_every_n_nodes && m.closures_since_optimization > 0) {
        m.Optimize(m.options.optimize_iterations, &stats_);
      }
    }
  }
  if (!m.scans.empty()) m.last_increment = m.last_local.between(record.local);
  if (m.scans.empty() || !odometry.isApprox(m.anchor_odometry, 1e-9)) {
    m.anchor_local = record.local;
    m.anchor_odometry = odometry;
  }
  record.node = static_cast<int>(m.nodes.size()) - 1;
  m.scans.push_back(record);
  m.last_local = record.local;
  ++stats_.scans;
}

void GraphSlam::Finish() {
  stats_.submap_bytes = 0;
  for (const auto& entry : impl_->submaps) stats_.submap_bytes += entry.submap->MemoryBytes();
  // The final optimisation, Trajectory() and BuildMap() need only the nodes and the graph: free the
  // fields and pyramids first (the end of the run was where the peak memory was).
  impl_->finished = true;
  impl_->active.clear();
  impl_->submaps.clear();
  impl_->submaps.shrink_to_fit();
  // Odometry edges make the graph disagree with the front end even without new closures.
  if (impl_->closures_since_optimization > 0 || stats_.optimizations == 0 || impl_->options.odometry_edges) {
    impl_->Optimize(impl_->options.final_optimize_iterations, &stats_);
  }
}

std::vector<Pose2> GraphSlam::Trajectory() const {
  const Impl& m = *impl_;
  std::vector<Pose2> poses;
  poses.reserve(m.scans.size());
  for (const Impl::ScanRecord& r : m.scans) {
    const Impl::Node& node = m.nodes[static_cast<std::size_t>(r.node)];
    poses.push_back(m.graph.pose(node.vertex) * node.local.between(r.local));
  }
  return poses;
}

}  // namespace semnav::slam
