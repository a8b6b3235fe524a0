#pragma once

// Whitespace-separated text tables of numbers, one record per line, as TUM trajectories and the SLAM
// benchmark's relation files are: blank lines and lines starting with '#' are skipped; every other
// line must start with `columns` finite numbers (anything after them is ignored, as the TUM tools do).

#include <filesystem>
#include <string_view>
#include <vector>

#include "semnav/core/error.h"

namespace semnav::io {

struct NumericRow {
  int line = 0;                // 1-based line number in the file, for errors about the row's meaning
  std::vector<double> values;  // exactly `columns` values
};

// Errors name the file and line and say what the columns are (`columns_description`, e.g.
// "timestamp tx ty tz qx qy qz qw").
Result<std::vector<NumericRow>> ReadNumericTable(const std::filesystem::path& path, int columns,
                                                 std::string_view columns_description);

}  // namespace semnav::io
