#pragma once

// OpenCV 4.6's darknet reader does not notice a .weights file that belongs to another .cfg: it
// reads floats in order and silently runs a garbage network (checked: Yolo-Fastest's cfg with the
// person-only weights still "works"). So semnav counts the parameters the cfg needs and compares
// them with the weights file's size before loading.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string_view>

#include "semnav/core/error.h"

namespace semnav::perception::internal {

// Float parameters a darknet cfg's layers need (conv weights, biases, batch-norm statistics);
// nullopt if the cfg uses a layer type this counter does not know (then no check is made).
// Errors for an unparsable cfg name the file and line.
Result<std::optional<std::int64_t>> DarknetParameterCount(std::string_view cfg_text, std::string_view cfg_name);

// Bytes of the darknet weights header for its version fields (12 + 4 or 12 + 8).
std::int64_t DarknetHeaderBytes(std::int32_t major, std::int32_t minor);

// Ok if the weights file holds exactly the parameters the cfg needs (or the cfg cannot be counted).
Status CheckDarknetWeights(const std::filesystem::path& cfg, const std::filesystem::path& weights);

}  // namespace semnav::perception::internal
