// The `semnav` command line: one subcommand per registered CommandSpec (see command.h).

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstdio>
#include <exception>
#include <iostream>

#include "command.h"
#include "semnav/core/error.h"
#include "semnav/core/version.h"

namespace semnav::cli {

std::vector<CommandSpec>& CommandRegistry() {
  static std::vector<CommandSpec> registry;
  return registry;
}

namespace {

int Main(int argc, char** argv) {
  CLI::App app{"semnav: semantic mapping and navigation for indoor mobile robots"};
  app.set_version_flag("--version", std::string("semnav ") + kVersion);
  app.require_subcommand(1);
  bool verbose = false;
  app.add_flag("-v,--verbose", verbose, "Debug logging on stderr");

  auto& registry = CommandRegistry();
  std::sort(registry.begin(), registry.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  std::function<int()> to_run;
  for (const CommandSpec& spec : registry) {
    CLI::App* command = app.add_subcommand(spec.name, spec.description);
    auto run = spec.setup(*command);
    command->callback([&to_run, run] { to_run = run; });
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help / --version are "errors" with exit code 0 in CLI11.
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitUsage;
  }
  spdlog::set_level(verbose ? spdlog::level::debug : spdlog::level::info);
  spdlog::set_pattern("[%^%l%$] %v");
  try {
    return to_run ? to_run() : kExitUsage;
  } catch (const SemnavError& e) {
    std::fprintf(stderr, "semnav: %s\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "semnav: %s\n", e.what());
    return kExitBadInput;
  }
}

}  // namespace
}  // namespace semnav::cli

int main(int argc, char** argv) { return semnav::cli::Main(argc, argv); }
