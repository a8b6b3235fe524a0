#pragma once

// SLAM configuration files (YAML), parsed at the edge: every key must be known (a typo is an error
// naming the file, line and key), values are checked by the options' Validate().
//
//   mode: graph            # or rbpf
//   laser_forward_offset: 0.1   # m, laser ahead of base_link (default: the log's PARAM robot_frontlaser_offset)
//   graph:                 # GraphSlamOptions fields, same names
//     node_min_distance: 0.15
//   rbpf:                  # RbpfOptions fields, same names (motion model: alpha1..alpha4)
//     particles: 30

#include <filesystem>

#include "semnav/core/error.h"
#include "semnav/slam/slam_runner.h"

namespace semnav::slam {

// Applies the file's settings on top of `defaults`.
Result<SlamConfig> ReadSlamConfig(const std::filesystem::path& path, const SlamConfig& defaults = {});

}  // namespace semnav::slam
