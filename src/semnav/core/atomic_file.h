#pragma once

// "Nothing is lost": every output file is written under a temporary name in the same folder and
// renamed into place only when complete, so a failed command never leaves a half-written file.

#include <filesystem>
#include <functional>
#include <string_view>

#include "semnav/core/error.h"

namespace semnav {

// Writes `content` to `path` atomically (temporary file + rename). Creates missing parent folders.
Status WriteFileAtomically(const std::filesystem::path& path, std::string_view content);

// Calls `writer` with a temporary path that keeps `path`'s extension (so cv::imwrite picks the
// format), then renames it to `path`. The temporary file is removed if `writer` fails or throws.
Status WriteFileAtomically(const std::filesystem::path& path,
                           const std::function<Status(const std::filesystem::path& temporary)>& writer);

// Reads a whole file; errors name the file.
Result<std::string> ReadFile(const std::filesystem::path& path);

}  // namespace semnav
