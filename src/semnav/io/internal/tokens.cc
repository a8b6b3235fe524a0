#include "semnav/io/internal/tokens.h"

#include <charconv>

#include "semnav/core/error.h"

namespace semnav::io::internal {

void Tokenize(std::string_view line, std::vector<std::string_view>* tokens) {
  tokens->clear();
  std::size_t i = 0;
  const std::size_t n = line.size();
  while (i < n) {
    while (i < n && (line[i] == ' ' || line[i] == '\t')) ++i;
    const std::size_t start = i;
    while (i < n && line[i] != ' ' && line[i] != '\t') ++i;
    if (i > start) tokens->push_back(line.substr(start, i - start));
  }
}

bool TryParseDouble(std::string_view token, double* value) {
  // from_chars rejects a leading '+', which printf("%+f") style writers produce.
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  if (token.empty()) return false;
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), *value);
  return ec == std::errc() && end == token.data() + token.size();
}

void ThrowParseError(const TokenContext& where, const std::string& field, const std::string& message) {
  throw SemnavError(
      MakeError(ErrorCode::kParseError, message).WithFile(*where.file).WithLine(where.line).WithField(field));
}

double ParseDouble(std::string_view token, const TokenContext& where, const std::string& field) {
  double value = 0.0;
  if (!TryParseDouble(token, &value)) ThrowParseError(where, field, "'" + std::string(token) + "' is not a number");
  return value;
}

std::int64_t ParseInt(std::string_view token, const TokenContext& where, const std::string& field) {
  std::int64_t value = 0;
  std::string_view digits = token;
  if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (digits.empty() || ec != std::errc() || end != digits.data() + digits.size()) {
    ThrowParseError(where, field, "'" + std::string(token) + "' is not an integer");
  }
  return value;
}

}  // namespace semnav::io::internal
