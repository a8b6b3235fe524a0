#include "semnav/nav/rooms_json.h"

#include <fmt/format.h>

#include <nlohmann/json.hpp>
#include <set>

#include "semnav/core/atomic_file.h"

namespace semnav::nav {
namespace {

using nlohmann::json;

// Field-checked reads; each throws SemnavError naming `source` and the field path.
struct Reader {
  std::string source;

  [[noreturn]] void Fail(const std::string& field, const std::string& what) const {
    throw SemnavError(MakeError(ErrorCode::kParseError, what).WithFile(source).WithField(field));
  }
  void OnlyKeys(const json& j, const std::string& field, const std::set<std::string>& keys) const {
    if (!j.is_object()) Fail(field, "expected an object");
    for (const auto& [key, value] : j.items()) {
      if (!keys.count(key)) Fail(field.empty() ? key : field + "." + key, "unknown key");
    }
  }
  const json& Get(const json& j, const std::string& field, const char* key) const {
    if (!j.contains(key)) Fail(field + "." + key, "missing");
    return j.at(key);
  }
  std::string String(const json& j, const std::string& field) const {
    if (!j.is_string()) Fail(field, "expected a string");
    return j.get<std::string>();
  }
  double Number(const json& j, const std::string& field) const {
    if (!j.is_number()) Fail(field, "expected a number");
    return j.get<double>();
  }
  std::vector<double> Numbers(const json& j, const std::string& field, std::size_t n) const {
    if (!j.is_array() || j.size() != n) Fail(field, fmt::format("expected an array of {} numbers", n));
    std::vector<double> v;
    for (std::size_t i = 0; i < n; ++i) v.push_back(Number(j[i], field));
    return v;
  }
};

RoomEntry ReadRoom(const Reader& r, const json& j, const std::string& f) {
  r.OnlyKeys(j, f, {"number", "name", "polygon"});
  RoomEntry room;
  room.number = r.String(r.Get(j, f, "number"), f + ".number");
  if (j.contains("name")) room.name = r.String(j.at("name"), f + ".name");
  if (j.contains("polygon")) {
    const json& polygon = j.at("polygon");
    if (!polygon.is_array() || (!polygon.empty() && polygon.size() < 3)) r.Fail(f + ".polygon", "expected >= 3 points");
    for (std::size_t i = 0; i < polygon.size(); ++i) {
      const auto p = r.Numbers(polygon[i], fmt::format("{}.polygon[{}]", f, i), 2);
      room.polygon.emplace_back(p[0], p[1]);
    }
  }
  return room;
}

DoorPlate ReadPlate(const Reader& r, const json& j, const std::string& f) {
  r.OnlyKeys(j, f, {"number", "position", "facing_yaw", "votes", "reads"});
  DoorPlate plate;
  plate.number = r.String(r.Get(j, f, "number"), f + ".number");
  const auto p = r.Numbers(r.Get(j, f, "position"), f + ".position", 3);
  plate.position = {p[0], p[1], p[2]};
  plate.facing_yaw = r.Number(r.Get(j, f, "facing_yaw"), f + ".facing_yaw");
  if (j.contains("votes")) plate.votes = static_cast<int>(r.Number(j.at("votes"), f + ".votes"));
  if (j.contains("reads")) plate.reads = static_cast<int>(r.Number(j.at("reads"), f + ".reads"));
  return plate;
}

// The simulator's ground_truth/rooms.json lists doors: {"room", "center", "width", "plate": {"text",
// "position", "facing_yaw"}}. Each plate is read as a door plate known from the plan (0 votes).
DoorPlate ReadDoor(const Reader& r, const json& j, const std::string& f) {
  r.OnlyKeys(j, f, {"room", "center", "width", "plate"});
  const json& plate_json = r.Get(j, f, "plate");
  r.OnlyKeys(plate_json, f + ".plate", {"text", "position", "facing_yaw"});
  DoorPlate plate;
  plate.number = r.String(r.Get(plate_json, f + ".plate", "text"), f + ".plate.text");
  const auto p = r.Numbers(r.Get(plate_json, f + ".plate", "position"), f + ".plate.position", 3);
  plate.position = {p[0], p[1], p[2]};
  plate.facing_yaw = r.Number(r.Get(plate_json, f + ".plate", "facing_yaw"), f + ".plate.facing_yaw");
  return plate;
}

}  // namespace

Result<RoomsFile> ParseRoomsJson(const std::string& text, const std::string& source) {
  const Reader r{source};
  try {
    const json j = json::parse(text);
    r.OnlyKeys(j, "", {"schema_version", "frame", "rooms", "door_plates", "doors"});
    if (r.Number(r.Get(j, "", "schema_version"), "schema_version") != kRoomsSchemaVersion) {
      r.Fail("schema_version", fmt::format("unsupported (this semnav reads {})", kRoomsSchemaVersion));
    }
    if (j.contains("frame") && r.String(j.at("frame"), "frame") != "map") r.Fail("frame", "must be \"map\"");
    RoomsFile file;
    for (const char* key : {"rooms", "door_plates", "doors"}) {
      if (j.contains(key) && !j.at(key).is_array()) r.Fail(key, "expected an array");
    }
    if (j.contains("rooms")) {
      for (std::size_t i = 0; i < j.at("rooms").size(); ++i) {
        file.rooms.push_back(ReadRoom(r, j.at("rooms")[i], fmt::format("rooms[{}]", i)));
      }
    }
    if (j.contains("door_plates")) {
      for (std::size_t i = 0; i < j.at("door_plates").size(); ++i) {
        file.door_plates.push_back(ReadPlate(r, j.at("door_plates")[i], fmt::format("door_plates[{}]", i)));
      }
    }
    if (j.contains("doors")) {
      for (std::size_t i = 0; i < j.at("doors").size(); ++i) {
        file.door_plates.push_back(ReadDoor(r, j.at("doors")[i], fmt::format("doors[{}]", i)));
      }
    }
    return file;
  } catch (const json::parse_error& e) {
    return MakeError(ErrorCode::kParseError, e.what()).WithFile(source);
  } catch (const SemnavError& e) {
    return e.error();
  }
}

Result<RoomsFile> ReadRoomsJson(const std::filesystem::path& path) {
  auto text = ReadFile(path);
  if (!text.ok()) return text.error();
  return ParseRoomsJson(*text, path.string());
}

std::string RoomsToJson(const RoomsFile& file) {
  json rooms = json::array();
  for (const RoomEntry& room : file.rooms) {
    json polygon = json::array();
    for (const Eigen::Vector2d& p : room.polygon) polygon.push_back({p.x(), p.y()});
    rooms.push_back({{"number", room.number}, {"name", room.name}, {"polygon", polygon}});
  }
  json plates = json::array();
  for (const DoorPlate& p : file.door_plates) {
    plates.push_back({{"number", p.number},
                      {"position", {p.position.x(), p.position.y(), p.position.z()}},
                      {"facing_yaw", p.facing_yaw},
                      {"votes", p.votes},
                      {"reads", p.reads}});
  }
  const json j = {{"schema_version", kRoomsSchemaVersion}, {"frame", "map"}, {"rooms", rooms}, {"door_plates", plates}};
  return j.dump(2) + "\n";
}

Status WriteRoomsJson(const std::filesystem::path& path, const RoomsFile& file) {
  return WriteFileAtomically(path, RoomsToJson(file));
}

}  // namespace semnav::nav
