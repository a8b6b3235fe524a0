#include "semnav/io/carmen_log.h"

#include <fmt/format.h>

#include <array>
#include <cmath>

#include "semnav/core/error.h"
#include "semnav/io/internal/carmen_parse.h"
#include "semnav/io/internal/line_reader.h"
#include "semnav/io/internal/tokens.h"

namespace semnav::io {
namespace {

constexpr std::array<std::string_view, 8> kKnownTypes = {"PARAM",     "ODOM",      "FLASER",    "ROBOTLASER1",
                                                        "RAWLASER1", "RAWLASER2", "RAWLASER3", "RAWLASER4"};
constexpr std::string_view kTicksType = "SEMNAV_TICKS";

}  // namespace

bool IsKnownCarmenLineType(std::string_view tag) {
  if (tag == kTicksType) return true;
  for (std::string_view known : kKnownTypes) {
    if (tag == known) return true;
  }
  return false;
}

struct CarmenReader::Impl {
  explicit Impl(const std::filesystem::path& path) : lines(path) {}
  internal::LineReader lines;
  std::vector<std::string_view> tokens;
};

CarmenReader::CarmenReader(const std::filesystem::path& path, const CarmenReaderOptions& options)
    : impl_(std::make_unique<Impl>(path)), options_(options) {
  if (!(options_.range_min >= 0.0)) {
    throw SemnavError(MakeError(ErrorCode::kInvalidArgument, "CarmenReaderOptions::range_min must be >= 0"));
  }
  if (options_.flaser_range_max > 0.0) {
    flaser_range_max_ = options_.flaser_range_max;
  } else {
    FindFlaserRangeMax();
  }
}

CarmenReader::~CarmenReader() = default;

const std::string& CarmenReader::path() const { return impl_->lines.path(); }

// First pass (see carmen_log.h): PARAM robot_front_laser_max, else the largest FLASER reading.
// Malformed lines are ignored here; the main pass reports them with their line number.
void CarmenReader::FindFlaserRangeMax() {
  double param_max = 0.0;
  double largest_reading = 0.0;
  std::string_view line;
  auto& tokens = impl_->tokens;
  while (impl_->lines.Next(&line)) {
    internal::Tokenize(line, &tokens);
    if (tokens.empty()) continue;
    if (tokens[0] == "FLASER") {
      internal::ScanFlaserMax(tokens, &largest_reading);
    } else if (tokens[0] == "PARAM" && tokens.size() >= 3 && tokens[1] == "robot_front_laser_max") {
      double v = 0.0;
      if (internal::TryParseDouble(tokens[2], &v) && v > 0.0) param_max = v;
    }
  }
  flaser_range_max_ = param_max > 0.0 ? param_max : largest_reading;
  impl_->lines.Rewind();
}

bool CarmenReader::Next(CarmenRecord* record) {
  std::string_view line;
  auto& tokens = impl_->tokens;
  while (impl_->lines.Next(&line)) {
    internal::Tokenize(line, &tokens);
    if (tokens.empty()) continue;
    const std::string_view tag = tokens[0];
    if (tag.front() == '#') {
      ++comment_lines_;
      continue;
    }
    if (auto it = line_counts_.find(tag); it != line_counts_.end()) {
      ++it->second;
    } else {
      line_counts_.emplace(std::string(tag), 1);
    }
    if (!IsKnownCarmenLineType(tag)) {
      ++unknown_lines_;
      continue;
    }
    record->line = impl_->lines.line_number();
    record->tag = tag;
    ParseLine(tag, record);
    return true;
  }
  return false;
}

void CarmenReader::ParseLine(std::string_view tag, CarmenRecord* record) {
  const internal::CarmenLineContext context{{&impl_->lines.path(), impl_->lines.line_number()}, &options_,
                                            flaser_range_max_};
  const auto& tokens = impl_->tokens;
  if (tag == "FLASER") {
    internal::ParseFlaserLine(tokens, context, record);
  } else if (tag == "ODOM") {
    internal::ParseOdomLine(tokens, context, record);
  } else if (tag == "PARAM") {
    internal::ParseParamLine(tokens, context, record);
  } else if (tag == "ROBOTLASER1") {
    internal::ParseRobotLaserLine(tokens, /*with_pose=*/true, context, record);
  } else if (tag == kTicksType) {
    internal::ParseTicksLine(tokens, context, record);
  } else {
    internal::ParseRobotLaserLine(tokens, /*with_pose=*/false, context, record);  // RAWLASER1-4
  }
}

std::vector<CarmenLaser> LoadScans(const std::filesystem::path& path, const CarmenReaderOptions& options,
                                   std::map<std::string, std::string>* params) {
  CarmenReader reader(path, options);
  std::vector<CarmenLaser> scans;
  CarmenRecord record;
  while (reader.Next(&record)) {
    if (record.type == CarmenRecordType::kLaser && record.laser.has_pose) scans.push_back(record.laser);
    if (record.type == CarmenRecordType::kParam && params != nullptr) (*params)[record.param.name] = record.param.value;
  }
  return scans;
}

double FrontLaserOffset(const std::map<std::string, std::string>& params) {
  const auto it = params.find("robot_frontlaser_offset");
  double offset = 0.0;
  if (it == params.end() || !internal::TryParseDouble(it->second, &offset) || !std::isfinite(offset)) return 0.0;
  return offset;
}

}  // namespace semnav::io
