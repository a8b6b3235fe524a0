#pragma once

// Writing what `semnav slam` produces: the TUM trajectory (one pose per scan, stamped with the scan's
// ipc_timestamp), the map (map_server YAML + PGM) and a PNG preview. Nothing is written unless every
// output can be produced; each file is written atomically.

#include <filesystem>
#include <vector>

#include "semnav/slam/slam_runner.h"

namespace semnav::slam {

// The trajectory is stamped with result.stamps (one per pose).
Status WriteSlamOutputs(const SlamRunResult& result, const std::filesystem::path& map_yaml,
                        const std::filesystem::path& trajectory);

}  // namespace semnav::slam
