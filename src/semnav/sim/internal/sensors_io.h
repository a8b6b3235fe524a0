#pragma once

// The `robot:` and `sensors:` sections of the world file (see world_io.h). Missing sections keep
// the defaults of RobotSpec / LaserSpec / CameraSpec.

#include <yaml-cpp/yaml.h>

#include <string>

#include "semnav/sim/world.h"

namespace semnav::sim::internal {

void ParseRobot(const YAML::Node& node, const std::string& file, RobotSpec& robot);
void ParseSensors(const YAML::Node& node, const std::string& file, World& world);

// Default cameras (used when the world file leaves a camera out).
CameraSpec DefaultRgbdCamera();
CameraSpec DefaultMonoCamera();

}  // namespace semnav::sim::internal
