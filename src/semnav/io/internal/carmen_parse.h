#pragma once

// Parsers of the single CARMEN line types (see semnav/io/carmen_log.h for the formats). Each takes
// the line's tokens (tokens[0] = the line type) and fills its part of the record or throws
// SemnavError "<file>:<line>: <TYPE> <field>: <problem>".

#include <string_view>
#include <vector>

#include "semnav/io/carmen_log.h"
#include "semnav/io/internal/tokens.h"

namespace semnav::io::internal {

struct CarmenLineContext {
  TokenContext where;
  const CarmenReaderOptions* options;
  double flaser_range_max;  // resolved sensor maximum for FLASER scans
};

void ParseParamLine(const std::vector<std::string_view>& t, const CarmenLineContext& c, CarmenRecord* r);
void ParseOdomLine(const std::vector<std::string_view>& t, const CarmenLineContext& c, CarmenRecord* r);
void ParseFlaserLine(const std::vector<std::string_view>& t, const CarmenLineContext& c, CarmenRecord* r);
// ROBOTLASER1 (with_pose = true) and RAWLASER1-4 (with_pose = false).
void ParseRobotLaserLine(const std::vector<std::string_view>& t, bool with_pose, const CarmenLineContext& c,
                         CarmenRecord* r);
void ParseTicksLine(const std::vector<std::string_view>& t, const CarmenLineContext& c, CarmenRecord* r);

// The FLASER beam count and the largest reading of a FLASER line, without errors (first pass).
bool ScanFlaserMax(const std::vector<std::string_view>& t, double* max_reading);

}  // namespace semnav::io::internal
