#include "semnav/slam/slam_config_io.h"

#include <yaml-cpp/yaml.h>

#include <functional>
#include <map>
#include <string>

namespace semnav::slam {
namespace {

using Setter = std::function<void(const YAML::Node&)>;
using Table = std::map<std::string, Setter>;

template <typename T>
Setter Set(T* field) {
  return [field](const YAML::Node& n) { *field = n.as<T>(); };
}

Table GraphTable(GraphSlamOptions* o) {
  return {{"resolution", Set(&o->resolution)},
          {"max_range", Set(&o->max_range)},
          {"sigma", Set(&o->field.sigma)},
          {"field_max_distance", Set(&o->field.max_distance)},
          {"front_end_field_by_occupancy", Set(&o->front_end_field_by_occupancy)},
          {"sub_cell_field", Set(&o->sub_cell_field)},
          {"front_end_translation_weight", Set(&o->front_end.translation_weight)},
          {"front_end_rotation_weight", Set(&o->front_end.rotation_weight)},
          {"front_end_lateral_weight", Set(&o->front_end.lateral_weight)},
          {"front_end_max_iterations", Set(&o->front_end.max_iterations)},
          {"guessed_prior_scale", Set(&o->guessed_prior_scale)},
          {"front_end_point_spacing", Set(&o->front_end_point_spacing)},
          {"rescue_score", Set(&o->rescue_score)},
          {"rescue_linear_window", Set(&o->rescue_linear_window)},
          {"rescue_angular_window", Set(&o->rescue_angular_window)},
          {"node_min_distance", Set(&o->node_min_distance)},
          {"node_min_angle", Set(&o->node_min_angle)},
          {"scans_per_submap", Set(&o->scans_per_submap)},
          {"intra_translation_weight", Set(&o->intra_translation_weight)},
          {"intra_rotation_weight", Set(&o->intra_rotation_weight)},
          {"loop_translation_weight", Set(&o->loop_translation_weight)},
          {"loop_rotation_weight", Set(&o->loop_rotation_weight)},
          {"loop_huber_delta", Set(&o->loop_huber_delta)},
          {"loop_information_from_covariance", Set(&o->loop_information_from_covariance)},
          {"intra_information_from_scan", Set(&o->intra_information_from_scan)},
          {"odometry_edges", Set(&o->odometry_edges)},
          {"odometry_translation_noise", Set(&o->odometry_translation_noise)},
          {"odometry_lateral_noise", Set(&o->odometry_lateral_noise)},
          {"odometry_rotation_noise", Set(&o->odometry_rotation_noise)},
          {"odometry_rotation_per_m", Set(&o->odometry_rotation_per_m)},
          {"odometry_min_translation_sigma", Set(&o->odometry_min_translation_sigma)},
          {"odometry_min_rotation_sigma", Set(&o->odometry_min_rotation_sigma)},
          {"odometry_huber_delta", Set(&o->odometry_huber_delta)},
          {"optimize_every_n_nodes", Set(&o->optimize_every_n_nodes)},
          {"optimize_iterations", Set(&o->optimize_iterations)},
          {"final_optimize_iterations", Set(&o->final_optimize_iterations)},
          {"loop_closure_every_n_nodes", Set(&o->loop_closure_every_n_nodes)},
          {"loop_max_distance", Set(&o->loop_max_distance)},
          {"loop_submap_cooldown_nodes", Set(&o->loop_submap_cooldown_nodes)},
          {"loop_max_closures_per_node", Set(&o->loop_max_closures_per_node)},
          {"loop_max_searches_per_node", Set(&o->loop_max_searches_per_node)},
          {"loop_min_score", Set(&o->loop_min_score)},
          {"loop_refined_min_score", Set(&o->loop_refined_min_score)},
          {"loop_base_linear_window", Set(&o->loop_base_linear_window)},
          {"loop_linear_window_per_m", Set(&o->loop_linear_window_per_m)},
          {"loop_window_from_graph_distance", Set(&o->loop_window_from_graph_distance)},
          {"loop_max_linear_window", Set(&o->loop_max_linear_window)},
          {"loop_base_angular_window", Set(&o->loop_base_angular_window)},
          {"loop_angular_window_per_m", Set(&o->loop_angular_window_per_m)},
          {"loop_max_angular_window", Set(&o->loop_max_angular_window)},
          {"loop_point_spacing", Set(&o->loop_point_spacing)},
          {"pyramid_levels", Set(&o->pyramid_levels)}};
}

Table RbpfTable(RbpfOptions* o) {
  return {{"particles", Set(&o->particles)},
          {"resolution", Set(&o->resolution)},
          {"max_range", Set(&o->max_range)},
          {"linear_update", Set(&o->linear_update)},
          {"angular_update", Set(&o->angular_update)},
          {"resample_threshold", Set(&o->resample_threshold)},
          {"alpha1", Set(&o->motion.alpha1)},
          {"alpha2", Set(&o->motion.alpha2)},
          {"alpha3", Set(&o->motion.alpha3)},
          {"alpha4", Set(&o->motion.alpha4)},
          {"sigma", Set(&o->sigma)},
          {"likelihood_skip", Set(&o->likelihood_skip)},
          {"likelihood_gain", Set(&o->likelihood_gain)},
          {"search_linear_step", Set(&o->search_linear_step)},
          {"search_angular_step", Set(&o->search_angular_step)},
          {"search_refinements", Set(&o->search_refinements)},
          {"proposal_linear_delta", Set(&o->proposal_linear_delta)},
          {"proposal_angular_delta", Set(&o->proposal_angular_delta)},
          {"sample_motion_before_matching", Set(&o->sample_motion_before_matching)},
          {"seed", Set(&o->seed)}};
}

Table OdometryTable(OdometryInterpolationOptions* o) {
  return {{"interpolate", Set(&o->enabled)}, {"laser_latency", Set(&o->laser_latency)}, {"max_gap", Set(&o->max_gap)}};
}

Error At(const std::filesystem::path& path, const YAML::Node& node, const std::string& key, const std::string& what) {
  return MakeError(ErrorCode::kParseError, what).WithFile(path.string()).WithLine(node.Mark().line + 1).WithField(key);
}

Status ApplySection(const std::filesystem::path& path, const std::string& section, const YAML::Node& node,
                    const Table& table) {
  if (!node.IsMap()) return At(path, node, section, "must be a mapping of option: value");
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    const auto it = table.find(key);
    if (it == table.end()) return At(path, kv.first, section + "." + key, "unknown key");
    try {
      it->second(kv.second);
    } catch (const YAML::Exception&) {
      return At(path, kv.second, section + "." + key, "value has the wrong type");
    }
  }
  return Status::Ok();
}

}  // namespace

Result<SlamConfig> ReadSlamConfig(const std::filesystem::path& path, const SlamConfig& defaults) {
  SlamConfig config = defaults;
  YAML::Node root;
  try {
    root = YAML::LoadFile(path.string());
  } catch (const YAML::BadFile&) {
    return MakeError(ErrorCode::kNotFound, "cannot open the SLAM config").WithFile(path.string());
  } catch (const YAML::Exception& e) {
    return MakeError(ErrorCode::kParseError, e.msg).WithFile(path.string()).WithLine(e.mark.line + 1);
  }
  if (root.IsNull()) return config;
  if (!root.IsMap()) return At(path, root, "", "must be a mapping");
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    Status status;
    if (key == "mode") {
      auto mode = ParseSlamMode(kv.second.as<std::string>());
      if (!mode.ok()) return At(path, kv.second, "mode", mode.error().message);
      config.mode = *mode;
    } else if (key == "graph") {
      status = ApplySection(path, key, kv.second, GraphTable(&config.graph));
    } else if (key == "rbpf") {
      status = ApplySection(path, key, kv.second, RbpfTable(&config.rbpf));
    } else if (key == "odometry") {
      status = ApplySection(path, key, kv.second, OdometryTable(&config.odometry));
    } else if (key == "laser_forward_offset") {
      try {
        config.laser_forward_offset = kv.second.as<double>();
      } catch (const YAML::Exception&) {
        return At(path, kv.second, key, "value has the wrong type (expected metres)");
      }
    } else {
      return At(path, kv.first, key, "unknown key (expected mode, graph, rbpf, odometry or laser_forward_offset)");
    }
    if (!status.ok()) return status.error();
  }
  if (Status s = config.Validate(); !s.ok()) {
    Error e = s.error();
    e.file = path.string();
    return e;
  }
  return config;
}

}  // namespace semnav::slam
