#pragma once

// Loading the YAML world file (format: docs/DATASET.md "World file"). Every problem is an Error
// naming the file, the line and the field ("office.yaml:42: objects[3].size: must be > 0"); unknown
// keys are errors.

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "semnav/core/error.h"
#include "semnav/sim/world.h"

namespace semnav::sim {

struct Route {
  std::vector<Eigen::Vector2d> waypoints;
  double start_yaw = 0.0;
};

Result<World> ParseWorld(std::string_view yaml_text, const std::string& file_name);
Result<World> LoadWorld(const std::filesystem::path& path);

// The route file given to `semnav sim --route`: the same `route:` section as the world file
// ({start_yaw_deg, waypoints: [[x, y], ...]}) at the top level.
Result<Route> ParseRoute(std::string_view yaml_text, const std::string& file_name);
Result<Route> LoadRoute(const std::filesystem::path& path);

// data/worlds/office.yaml, embedded in the binary at build time.
std::string_view BuiltinWorldYaml();
inline constexpr const char* kBuiltinWorldName = "office.yaml (built-in)";
Result<World> LoadBuiltinWorld();

}  // namespace semnav::sim
