#pragma once

// Access to ../shared (real data) from tests. Where it is absent a test skips with a message,
// except under CI=true, where a missing ../shared is a failure (CI always has it).

#include <gtest/gtest.h>

#include <filesystem>
#include <optional>
#include <string>

namespace semnav::testing {

// ../shared beside the repository root, or $SEMNAV_SHARED_DIR. nullopt when absent.
std::optional<std::filesystem::path> SharedDataDir();
// The repository root (for data/ and models/ files committed with the code).
std::filesystem::path SourceDir();
// Path of the built `semnav` executable, for end-to-end command tests.
std::filesystem::path CliPath();
bool RunningInCi();

// A fresh temporary folder removed when the object goes out of scope.
class TemporaryDirectory {
 public:
  TemporaryDirectory();
  ~TemporaryDirectory();
  TemporaryDirectory(const TemporaryDirectory&) = delete;
  TemporaryDirectory& operator=(const TemporaryDirectory&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

struct CommandResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};
// Runs a shell command line and captures its output.
CommandResult RunCommand(const std::string& command_line);

}  // namespace semnav::testing

// Declares `variable` = the shared folder's path (std::filesystem::path) or skips / fails the test.
#define SEMNAV_REQUIRE_SHARED_DATA(variable)                                                        \
  const auto variable##_optional = ::semnav::testing::SharedDataDir();                              \
  if (!variable##_optional) {                                                                       \
    if (::semnav::testing::RunningInCi()) {                                                         \
      FAIL() << "../shared is missing, and CI=true: shared data tests must not skip in CI";         \
    }                                                                                               \
    GTEST_SKIP() << "../shared not found (set SEMNAV_SHARED_DIR): skipping a test on real data";    \
  }                                                                                                 \
  const std::filesystem::path variable = *variable##_optional
