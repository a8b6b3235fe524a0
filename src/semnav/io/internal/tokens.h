#pragma once

// Whitespace tokenising and strict number parsing for line-oriented text formats, with errors that
// name the file, the line and the field.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace semnav::io::internal {

// Splits `line` at runs of spaces and tabs into `tokens` (views into `line`; cleared first).
void Tokenize(std::string_view line, std::vector<std::string_view>* tokens);

// Where a token comes from, for error messages: "<file>:<line>: <field>: <message>".
struct TokenContext {
  const std::string* file;
  int line;
};

// The whole token must be a number (std::from_chars: no locale, no trailing characters). Throws
// SemnavError (kParseError) "'<token>' is not a number" with `field`. Accepts "nan"/"inf": callers
// that must reject them check std::isfinite.
double ParseDouble(std::string_view token, const TokenContext& where, const std::string& field);
std::int64_t ParseInt(std::string_view token, const TokenContext& where, const std::string& field);
// Like ParseDouble but returns false instead of throwing.
bool TryParseDouble(std::string_view token, double* value);

[[noreturn]] void ThrowParseError(const TokenContext& where, const std::string& field, const std::string& message);

}  // namespace semnav::io::internal
