#pragma once

// JSON file helpers on nlohmann-json: reading with errors that name the file and the field path
// ("run.json: objects[2].position[0]: expected a number"), syntax errors with their line, and atomic
// writing.
//
//   const JsonFile file = ReadJsonFile(path).ValueOrThrow();
//   const JsonValue root = file.root();
//   root.CheckKeys({"resolution", "objects"});             // an unknown key is an error
//   const double resolution = root["resolution"].Number();  // missing -> "<file>: resolution: missing"
//   for (const JsonValue& o : root["objects"].Elements()) o["class"].String();

#include <filesystem>
#include <initializer_list>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "semnav/core/error.h"

namespace semnav::io {

// A value inside a parsed file plus where it is; accessors throw SemnavError (kParseError) naming the
// file and the field path.
class JsonValue {
 public:
  JsonValue(const nlohmann::json* value, std::string path, std::shared_ptr<const std::string> file)
      : value_(value), path_(std::move(path)), file_(std::move(file)) {}

  // Member access: a missing member is not an error until it is read (use Has / Optional).
  JsonValue operator[](const std::string& key) const;
  JsonValue operator[](std::size_t index) const;
  bool Has(const std::string& key) const;
  bool exists() const { return value_ != nullptr; }

  double Number() const;                  // finite number
  double NumberOr(double fallback) const;  // fallback when missing
  std::int64_t Integer() const;
  bool Bool() const;
  std::string String() const;
  std::vector<JsonValue> Elements() const;  // of an array
  // An object whose keys are all in `known`.
  void CheckKeys(std::initializer_list<const char*> known) const;

  const nlohmann::json& raw() const;
  const std::string& path() const { return path_; }
  [[noreturn]] void Fail(const std::string& message) const;

 private:
  const nlohmann::json* value_;  // nullptr = missing
  std::string path_;
  std::shared_ptr<const std::string> file_;
};

class JsonFile {
 public:
  JsonFile(nlohmann::json json, std::string file)
      : json_(std::make_shared<nlohmann::json>(std::move(json))),
        file_(std::make_shared<const std::string>(std::move(file))) {}
  JsonValue root() const { return JsonValue(json_.get(), "", file_); }
  const nlohmann::json& json() const { return *json_; }

 private:
  std::shared_ptr<nlohmann::json> json_;
  std::shared_ptr<const std::string> file_;
};

// Reads and parses; a syntax error is "<file>:<line>: JSON syntax error: <what>".
Result<JsonFile> ReadJsonFile(const std::filesystem::path& path);
// Writes `json` (pretty-printed with `indent` spaces, trailing newline) atomically.
Status WriteJsonFile(const std::filesystem::path& path, const nlohmann::json& json, int indent = 2);
Status WriteJsonFile(const std::filesystem::path& path, const nlohmann::ordered_json& json, int indent = 2);

}  // namespace semnav::io
