#include "semnav/io/numeric_table.h"

#include <fmt/format.h>

#include <cmath>
#include <sstream>
#include <string>

#include "semnav/core/atomic_file.h"

namespace semnav::io {

Result<std::vector<NumericRow>> ReadNumericTable(const std::filesystem::path& path, int columns,
                                                 std::string_view columns_description) {
  SEMNAV_CHECK(columns > 0, "a table needs at least one column");
  auto content = ReadFile(path);
  if (!content.ok()) return content.error();
  std::istringstream in(*content);
  std::string line;
  std::vector<NumericRow> rows;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    std::istringstream fields(line);
    NumericRow row{line_number, std::vector<double>(static_cast<std::size_t>(columns))};
    for (double& x : row.values) {
      if (!(fields >> x) || !std::isfinite(x)) {
        return MakeError(ErrorCode::kParseError, fmt::format("expected {} numbers: {}", columns, columns_description))
            .WithFile(path.string())
            .WithLine(line_number);
      }
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace semnav::io
