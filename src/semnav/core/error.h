#pragma once

// Two tiers of errors (Cartographer / Sophus habit):
//  * expected failures (bad input files, unreachable goals ...) are values: `Error`, carried by
//    `Result<T>` / `Status`, or thrown as `SemnavError` where a deep call stack makes that clearer;
//  * broken invariants (a bug in semnav) abort through SEMNAV_CHECK.

#include <cstdio>
#include <cstdlib>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <variant>

namespace semnav {

enum class ErrorCode {
  kInvalidArgument,  // a value is out of range or malformed
  kParseError,       // a file's content cannot be parsed
  kNotFound,         // a file, field or named thing does not exist
  kIoError,          // the OS refused a read or write
  kUnsupported,      // valid input that semnav cannot handle (e.g. a model OpenCV 4.6 can't load)
  kFailedPrecondition,
  kStartOccupied,
  kGoalUnreachable,
  kNoPath,
};

const char* ErrorCodeName(ErrorCode code);

// What failed and where: `file:line: field: message`. Empty parts are left out.
struct Error {
  ErrorCode code = ErrorCode::kInvalidArgument;
  std::string message;
  std::string file;   // the input file the problem is in, if any
  int line = 0;       // 1-based line in `file`, 0 when not line-oriented
  std::string field;  // the field / key / column, if known

  // The one-line form used everywhere: "map.yaml:3: resolution: must be > 0".
  std::string ToString() const;

  Error&& WithFile(std::string f) && { file = std::move(f); return std::move(*this); }
  Error&& WithLine(int l) && { line = l; return std::move(*this); }
  Error&& WithField(std::string f) && { field = std::move(f); return std::move(*this); }
};

inline Error MakeError(ErrorCode code, std::string message) {
  Error e;
  e.code = code;
  e.message = std::move(message);
  return e;
}

// Exception form of Error, for code paths where returning Result through many layers would obscure
// the logic (parsers). The CLI catches it at the edge and prints Error::ToString().
class SemnavError : public std::runtime_error {
 public:
  explicit SemnavError(Error error) : std::runtime_error(error.ToString()), error_(std::move(error)) {}
  const Error& error() const { return error_; }

 private:
  Error error_;
};

// A value or an Error (std::expected is C++23; this is the subset semnav needs).
template <typename T>
class [[nodiscard]] Result {
 public:
  Result(T value) : storage_(std::move(value)) {}        // NOLINT: implicit by design
  Result(Error error) : storage_(std::move(error)) {}    // NOLINT: implicit by design

  bool ok() const { return std::holds_alternative<T>(storage_); }
  explicit operator bool() const { return ok(); }

  const T& value() const& { Ensure(); return std::get<T>(storage_); }
  T& value() & { Ensure(); return std::get<T>(storage_); }
  T&& value() && { Ensure(); return std::get<T>(std::move(storage_)); }
  const T& operator*() const& { return value(); }
  T& operator*() & { return value(); }
  const T* operator->() const { return &value(); }
  T* operator->() { return &value(); }

  const Error& error() const { return std::get<Error>(storage_); }

  // Returns the value or throws SemnavError: for callers that propagate by exception.
  T ValueOrThrow() && {
    if (!ok()) throw SemnavError(std::get<Error>(std::move(storage_)));
    return std::get<T>(std::move(storage_));
  }

 private:
  void Ensure() const {
    if (!ok()) {
      std::fprintf(stderr, "semnav: Result::value() on an error: %s\n", error().ToString().c_str());
      std::abort();
    }
  }
  std::variant<T, Error> storage_;
};

// Success or an Error.
class [[nodiscard]] Status {
 public:
  Status() = default;
  Status(Error error) : error_(std::move(error)) {}  // NOLINT: implicit by design
  static Status Ok() { return Status(); }
  bool ok() const { return !error_.has_value(); }
  explicit operator bool() const { return ok(); }
  const Error& error() const { return *error_; }
  void ThrowIfError() const {
    if (error_) throw SemnavError(*error_);
  }

 private:
  std::optional<Error> error_;
};

[[noreturn]] void CheckFailed(const char* expression, const char* file, int line, const std::string& message);

}  // namespace semnav

// Aborts with a message when an invariant does not hold. Not for input validation.
#define SEMNAV_CHECK(condition, message)                                        \
  do {                                                                          \
    if (!(condition)) ::semnav::CheckFailed(#condition, __FILE__, __LINE__, (message)); \
  } while (false)
