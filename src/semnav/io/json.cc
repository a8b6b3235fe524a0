#include "semnav/io/json.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "semnav/core/atomic_file.h"

namespace semnav::io {
namespace {

const char* TypeName(const nlohmann::json& j) { return j.type_name(); }

}  // namespace

void JsonValue::Fail(const std::string& message) const {
  throw SemnavError(MakeError(ErrorCode::kParseError, message).WithFile(*file_).WithField(path_));
}

const nlohmann::json& JsonValue::raw() const {
  if (value_ == nullptr) Fail("missing");
  return *value_;
}

JsonValue JsonValue::operator[](const std::string& key) const {
  const nlohmann::json& j = raw();
  if (!j.is_object()) Fail(fmt::format("expected an object, got {}", TypeName(j)));
  const std::string child = path_.empty() ? key : path_ + "." + key;
  const auto it = j.find(key);
  return JsonValue(it == j.end() ? nullptr : &*it, child, file_);
}

JsonValue JsonValue::operator[](std::size_t index) const {
  const nlohmann::json& j = raw();
  if (!j.is_array()) Fail(fmt::format("expected an array, got {}", TypeName(j)));
  const std::string child = fmt::format("{}[{}]", path_, index);
  if (index >= j.size()) {
    JsonValue(nullptr, child, file_).Fail(fmt::format("missing (array has {} elements)", j.size()));
  }
  return JsonValue(&j[index], child, file_);
}

bool JsonValue::Has(const std::string& key) const { return raw().is_object() && raw().contains(key); }

double JsonValue::Number() const {
  const nlohmann::json& j = raw();
  if (!j.is_number()) Fail(fmt::format("expected a number, got {}", TypeName(j)));
  const double v = j.get<double>();
  if (!std::isfinite(v)) Fail("expected a finite number");
  return v;
}

double JsonValue::NumberOr(double fallback) const { return value_ == nullptr ? fallback : Number(); }

std::int64_t JsonValue::Integer() const {
  const nlohmann::json& j = raw();
  if (!j.is_number_integer()) Fail(fmt::format("expected an integer, got {}", j.is_number() ? j.dump() : TypeName(j)));
  return j.get<std::int64_t>();
}

bool JsonValue::Bool() const {
  const nlohmann::json& j = raw();
  if (!j.is_boolean()) Fail(fmt::format("expected true or false, got {}", TypeName(j)));
  return j.get<bool>();
}

std::string JsonValue::String() const {
  const nlohmann::json& j = raw();
  if (!j.is_string()) Fail(fmt::format("expected a string, got {}", TypeName(j)));
  return j.get<std::string>();
}

std::vector<JsonValue> JsonValue::Elements() const {
  const nlohmann::json& j = raw();
  if (!j.is_array()) Fail(fmt::format("expected an array, got {}", TypeName(j)));
  std::vector<JsonValue> out;
  out.reserve(j.size());
  for (std::size_t i = 0; i < j.size(); ++i) out.emplace_back(&j[i], fmt::format("{}[{}]", path_, i), file_);
  return out;
}

void JsonValue::CheckKeys(std::initializer_list<const char*> known) const {
  const nlohmann::json& j = raw();
  if (!j.is_object()) Fail(fmt::format("expected an object, got {}", TypeName(j)));
  for (const auto& item : j.items()) {
    if (std::none_of(known.begin(), known.end(), [&](const char* k) { return item.key() == k; })) {
      (*this)[item.key()].Fail("unknown key");
    }
  }
}

Result<JsonFile> ReadJsonFile(const std::filesystem::path& path) {
  Result<std::string> text = ReadFile(path);
  if (!text.ok()) return text.error();
  try {
    return JsonFile(nlohmann::json::parse(*text), path.string());
  } catch (const nlohmann::json::parse_error& e) {
    // e.byte is the 1-based offset of the offending byte; count the lines before it.
    const std::size_t end = std::min<std::size_t>(e.byte > 0 ? e.byte - 1 : 0, text->size());
    const int line =
        1 + static_cast<int>(std::count(text->begin(), text->begin() + static_cast<std::ptrdiff_t>(end), '\n'));
    std::string what = e.what();
    // nlohmann's message is "[json.exception.parse_error.101] parse error at line L, column C: <what>".
    if (const auto colon = what.find(": "); colon != std::string::npos) what = what.substr(colon + 2);
    return MakeError(ErrorCode::kParseError, "JSON syntax error: " + what).WithFile(path.string()).WithLine(line);
  }
}

Status WriteJsonFile(const std::filesystem::path& path, const nlohmann::json& json, int indent) {
  return WriteFileAtomically(path, json.dump(indent) + "\n");
}

Status WriteJsonFile(const std::filesystem::path& path, const nlohmann::ordered_json& json, int indent) {
  return WriteFileAtomically(path, json.dump(indent) + "\n");
}

}  // namespace semnav::io
