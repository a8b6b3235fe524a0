#include "semnav/core/testing/shared_data.h"

#include <array>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string_view>

namespace semnav::testing {

std::filesystem::path SourceDir() { return SEMNAV_SOURCE_DIR; }
std::filesystem::path CliPath() { return SEMNAV_CLI_PATH; }

bool RunningInCi() {
  const char* ci = std::getenv("CI");
  return ci != nullptr && std::string_view(ci) == "true";
}

std::optional<std::filesystem::path> SharedDataDir() {
  if (const char* dir = std::getenv("SEMNAV_SHARED_DIR"); dir != nullptr && *dir != '\0') {
    if (std::filesystem::is_directory(dir)) return std::filesystem::path(dir);
    return std::nullopt;
  }
  const std::filesystem::path candidate = SourceDir().parent_path() / "shared";
  if (std::filesystem::is_directory(candidate / "datasets")) return candidate;
  return std::nullopt;
}

TemporaryDirectory::TemporaryDirectory() {
  std::random_device device;
  const auto base = std::filesystem::temp_directory_path();
  for (int attempt = 0; attempt < 100; ++attempt) {
    auto candidate = base / ("semnav-test-" + std::to_string(device()));
    if (std::filesystem::create_directory(candidate)) {
      path_ = candidate;
      return;
    }
  }
  std::abort();
}

TemporaryDirectory::~TemporaryDirectory() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

CommandResult RunCommand(const std::string& command_line) {
  CommandResult result;
  const std::string full = command_line + " 2>&1";
  FILE* pipe = ::popen(full.c_str(), "r");
  if (pipe == nullptr) return result;
  std::array<char, 4096> buffer{};
  size_t n = 0;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) result.output.append(buffer.data(), n);
  const int status = ::pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

}  // namespace semnav::testing
