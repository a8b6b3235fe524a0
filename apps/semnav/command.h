#pragma once

// Every subcommand lives in its own <name>_command.cc and registers itself with SEMNAV_COMMAND;
// main.cc knows none of them. A command's run function returns the process exit code, or throws
// semnav::SemnavError for an input problem (exit 2, one line on stderr).

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

namespace semnav::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitUsage = 1;
inline constexpr int kExitBadInput = 2;
// The run completed and wrote its report, but a check it reports on failed (`semnav demo`).
inline constexpr int kExitCheckFailed = 3;

struct CommandSpec {
  std::string name;
  std::string description;
  // Adds the subcommand's options to `command` and returns the function that runs it.
  std::function<std::function<int()>(CLI::App& command)> setup;
};

std::vector<CommandSpec>& CommandRegistry();

struct CommandRegistrar {
  explicit CommandRegistrar(CommandSpec spec) { CommandRegistry().push_back(std::move(spec)); }
};

}  // namespace semnav::cli

#define SEMNAV_CONCAT_INNER(a, b) a##b
#define SEMNAV_CONCAT(a, b) SEMNAV_CONCAT_INNER(a, b)
#define SEMNAV_COMMAND(...) \
  static const ::semnav::cli::CommandRegistrar SEMNAV_CONCAT(semnav_command_registrar_, __COUNTER__){__VA_ARGS__}
