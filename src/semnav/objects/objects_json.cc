#include "semnav/objects/objects_json.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <set>

#include "semnav/core/atomic_file.h"

namespace semnav::objects {
namespace {

using nlohmann::json;

Error FieldError(const std::string& source, const std::string& field, const std::string& message) {
  return MakeError(ErrorCode::kParseError, message).WithFile(source).WithField(field);
}

// Thrown inside the parser, turned into a Result at the top: keeps the per-field checks short.
struct FieldProblem {
  std::string field;
  std::string message;
};

double Number(const json& j, const std::string& field) {
  if (!j.is_number()) throw FieldProblem{field, "expected a number"};
  const double value = j.get<double>();
  if (!std::isfinite(value)) throw FieldProblem{field, "expected a finite number"};
  return value;
}

Eigen::Vector3d Vector3(const json& j, const std::string& field) {
  if (!j.is_array() || j.size() != 3) throw FieldProblem{field, "expected an array of 3 numbers"};
  return {Number(j[0], field + "[0]"), Number(j[1], field + "[1]"), Number(j[2], field + "[2]")};
}

std::string String(const json& j, const std::string& field) {
  if (!j.is_string()) throw FieldProblem{field, "expected a string"};
  std::string value = j.get<std::string>();
  if (value.empty()) throw FieldProblem{field, "must not be empty"};
  return value;
}

MappedObject ParseObject(const json& j, const std::string& at) {
  if (!j.is_object()) throw FieldProblem{at, "expected an object"};
  // "room" is the simulator's ground-truth annotation (the room number the object stands in).
  static const std::set<std::string> kKnown = {"id",  "class",      "position",     "size",
                                               "yaw", "confidence", "observations", "room"};
  for (const auto& [key, value] : j.items()) {
    if (!kKnown.contains(key)) throw FieldProblem{at + "." + key, "unknown key"};
  }
  for (const char* required : {"id", "class", "position"}) {
    if (!j.contains(required)) throw FieldProblem{at + "." + required, "missing"};
  }
  MappedObject object;
  object.id = j["id"].is_number_integer() ? std::to_string(j["id"].get<long long>()) : String(j["id"], at + ".id");
  object.class_name = String(j["class"], at + ".class");
  object.position = Vector3(j["position"], at + ".position");
  if (j.contains("size")) {
    object.size = Vector3(j["size"], at + ".size");
    if ((object.size.array() < 0.0).any()) throw FieldProblem{at + ".size", "must be >= 0"};
  }
  if (j.contains("room") && !j["room"].is_string() && !j["room"].is_null()) {
    throw FieldProblem{at + ".room", "expected a string or null"};
  }
  if (j.contains("yaw")) object.yaw = Number(j["yaw"], at + ".yaw");
  if (j.contains("confidence")) {
    object.confidence = Number(j["confidence"], at + ".confidence");
    if (object.confidence < 0.0 || object.confidence > 1.0) throw FieldProblem{at + ".confidence", "must be in [0, 1]"};
  }
  if (j.contains("observations")) {
    if (!j["observations"].is_number_integer() || j["observations"].get<long long>() < 0) {
      throw FieldProblem{at + ".observations", "expected a non-negative integer"};
    }
    object.observations = j["observations"].get<int>();
  }
  return object;
}

ObjectMapFile ParseFile(const json& root) {
  if (!root.is_object()) throw FieldProblem{"", "expected a JSON object at the top level"};
  for (const auto& [key, value] : root.items()) {
    if (key != "schema_version" && key != "frame" && key != "objects") throw FieldProblem{key, "unknown key"};
  }
  if (!root.contains("schema_version")) throw FieldProblem{"schema_version", "missing"};
  if (!root["schema_version"].is_number_integer()) throw FieldProblem{"schema_version", "expected an integer"};
  ObjectMapFile file;
  file.schema_version = root["schema_version"].get<int>();
  if (file.schema_version != kObjectsSchemaVersion) {
    throw FieldProblem{"schema_version", fmt::format("unsupported version {} (this semnav reads {})",
                                                     file.schema_version, kObjectsSchemaVersion)};
  }
  if (root.contains("frame")) file.frame = String(root["frame"], "frame");
  if (!root.contains("objects")) throw FieldProblem{"objects", "missing"};
  if (!root["objects"].is_array()) throw FieldProblem{"objects", "expected an array"};
  std::set<std::string> ids;
  for (std::size_t i = 0; i < root["objects"].size(); ++i) {
    const std::string at = fmt::format("objects[{}]", i);
    file.objects.push_back(ParseObject(root["objects"][i], at));
    if (!ids.insert(file.objects.back().id).second) throw FieldProblem{at + ".id", "duplicate id"};
  }
  return file;
}

}  // namespace

Result<ObjectMapFile> ParseObjectsJson(const std::string& text, const std::string& source) {
  json root;
  try {
    root = json::parse(text);
  } catch (const json::parse_error& e) {
    // nlohmann reports a byte offset; turn it into the line the CLI prints.
    const std::size_t offset = std::min<std::size_t>(e.byte, text.size());
    const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(offset), '\n'));
    return MakeError(ErrorCode::kParseError, "not valid JSON").WithFile(source).WithLine(line);
  }
  try {
    return ParseFile(root);
  } catch (const FieldProblem& problem) {
    return FieldError(source, problem.field, problem.message);
  }
}

Result<ObjectMapFile> ReadObjectsJson(const std::filesystem::path& path) {
  Result<std::string> text = ReadFile(path);
  if (!text) return text.error();
  return ParseObjectsJson(*text, path.string());
}

std::string ObjectsToJson(const ObjectMapFile& file) {
  nlohmann::ordered_json objects = nlohmann::ordered_json::array();
  for (const MappedObject& o : file.objects) {
    objects.push_back(nlohmann::ordered_json{{"id", o.id},
                       {"class", o.class_name},
                       {"position", {o.position.x(), o.position.y(), o.position.z()}},
                       {"size", {o.size.x(), o.size.y(), o.size.z()}},
                       {"yaw", o.yaw},
                       {"confidence", o.confidence},
                       {"observations", o.observations}});
  }
  const nlohmann::ordered_json root = {{"schema_version", file.schema_version}, {"frame", file.frame}, {"objects", objects}};
  return root.dump(2) + "\n";
}

Status WriteObjectsJson(const std::filesystem::path& path, const ObjectMapFile& file) {
  return WriteFileAtomically(path, ObjectsToJson(file));
}

}  // namespace semnav::objects
