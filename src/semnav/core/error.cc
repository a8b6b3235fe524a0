#include "semnav/core/error.h"

#include <fmt/format.h>

namespace semnav {

const char* ErrorCodeName(ErrorCode code) {
  switch (code) {
    case ErrorCode::kInvalidArgument: return "invalid argument";
    case ErrorCode::kParseError: return "parse error";
    case ErrorCode::kNotFound: return "not found";
    case ErrorCode::kIoError: return "I/O error";
    case ErrorCode::kUnsupported: return "unsupported";
    case ErrorCode::kFailedPrecondition: return "failed precondition";
    case ErrorCode::kStartOccupied: return "start occupied";
    case ErrorCode::kGoalUnreachable: return "goal unreachable";
    case ErrorCode::kNoPath: return "no path";
  }
  return "unknown error";
}

std::string Error::ToString() const {
  std::string out;
  if (!file.empty()) {
    out += file;
    if (line > 0) out += fmt::format(":{}", line);
    out += ": ";
  }
  if (!field.empty()) out += field + ": ";
  out += message;
  return out;
}

void CheckFailed(const char* expression, const char* file, int line, const std::string& message) {
  std::fprintf(stderr, "semnav: internal error: %s:%d: check '%s' failed: %s\n", file, line, expression,
               message.c_str());
  std::abort();
}

}  // namespace semnav
