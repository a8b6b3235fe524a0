// `semnav version`: the same as `semnav --version`, plus the versions of the main dependencies.

#include <Eigen/Core>
#include <fmt/format.h>
#include <opencv2/core/version.hpp>

#include "command.h"
#include "semnav/core/version.h"

namespace semnav::cli {
namespace {

SEMNAV_COMMAND(CommandSpec{
    "version", "Print semnav's version and its main dependencies' versions",
    [](CLI::App&) -> std::function<int()> {
      return [] {
        fmt::print("semnav {}\nEigen {}.{}.{}\nOpenCV {}\n", kVersion, EIGEN_WORLD_VERSION, EIGEN_MAJOR_VERSION,
                   EIGEN_MINOR_VERSION, CV_VERSION);
        return kExitOk;
      };
    }});

}  // namespace
}  // namespace semnav::cli
