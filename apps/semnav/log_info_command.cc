// `semnav log-info LOG`: line counts per type, beams per scan, time span and odometry path length of
// a CARMEN log (plain or .gz). The figures are defined in semnav/io/log_info.h.

#include <fmt/format.h>

#include "command.h"
#include "semnav/io/log_info.h"

namespace semnav::cli {
namespace {

SEMNAV_COMMAND(CommandSpec{
    "log-info", "Print line counts, beams per scan, time span and odometry path length of a CARMEN log",
    [](CLI::App& command) -> std::function<int()> {
      auto log = std::make_shared<std::string>();
      auto range_max = std::make_shared<double>(0.0);
      command.add_option("LOG", *log, "CARMEN log file (.clf/.log, plain or .gz)")->required();
      command.add_option("--range-max", *range_max,
                         "FLASER sensor maximum in m (default: PARAM robot_front_laser_max, else the largest "
                         "reading in the log)")
          ->check(CLI::NonNegativeNumber);
      return [log, range_max] {
        io::CarmenReaderOptions options;
        options.flaser_range_max = *range_max;
        fmt::print("{}", io::FormatLogInfo(io::ComputeLogInfo(*log, options)));
        return kExitOk;
      };
    }});

}  // namespace
}  // namespace semnav::cli
