#include "semnav/sim/world_io.h"

#include <yaml-cpp/yaml.h>

#include <cmath>

#include "semnav/core/angle.h"
#include "semnav/core/atomic_file.h"
#include "semnav/sim/builtin_world_data.h"
#include "semnav/core/coco_classes.h"
#include "semnav/sim/internal/sensors_io.h"
#include "semnav/sim/internal/yaml_fields.h"

namespace semnav::sim {
namespace {

using internal::FailAt;
using internal::YamlFields;

std::string Index(const std::string& list, std::size_t i) { return list + "[" + std::to_string(i) + "]"; }

YAML::Node RequireList(YamlFields& fields, const std::string& key, bool required) {
  YAML::Node list = required ? fields.Required(key) : fields.Optional(key);
  if (list && !list.IsSequence()) fields.Fail(list, key, "expected a list");
  return list;
}

void ParseWalls(YamlFields& top, World& world) {
  const YAML::Node list = RequireList(top, "walls", true);
  for (std::size_t i = 0; i < list.size(); ++i) {
    YamlFields f(list[i], Index("walls", i), top.file());
    const bool closed = f.Bool("closed", false);
    const std::vector<Eigen::Vector2d> points =
        internal::NodePoints(f.Required("points"), closed ? 3 : 2, top.file(), f.FieldPath("points"));
    const double thickness = f.Double("thickness", 0.1);
    if (!(thickness > 0.0)) f.Fail(f.Optional("thickness"), "thickness", "must be > 0");
    f.Finish();
    const std::size_t n = points.size();
    for (std::size_t k = 0; k + 1 < n + (closed ? 1 : 0); ++k) {
      const Eigen::Vector2d& a = points[k];
      const Eigen::Vector2d& b = points[(k + 1) % n];
      if ((b - a).norm() < 1e-6) {
        FailAt(list[i]["points"], top.file(), f.FieldPath("points"), "two consecutive points are equal");
      }
      world.walls.push_back({a, b, thickness});
    }
  }
}

void ParseRooms(YamlFields& top, World& world) {
  const YAML::Node list = RequireList(top, "rooms", false);
  for (std::size_t i = 0; list && i < list.size(); ++i) {
    YamlFields f(list[i], Index("rooms", i), top.file());
    Room room;
    room.number = f.String("number");
    room.name = f.String("name", "room " + room.number);
    room.polygon = internal::NodePoints(f.Required("polygon"), 3, top.file(), f.FieldPath("polygon"));
    f.Finish();
    for (const Room& other : world.rooms) {
      if (other.number == room.number) f.Fail(list[i]["number"], "number", "room number '" + room.number + "' used twice");
    }
    world.rooms.push_back(std::move(room));
  }
}

// Cuts the opening of `door` out of every wall segment the door centre lies on; returns how many.
int CutDoorOpening(const Door& door, std::vector<WallSegment>& walls, Eigen::Vector2d* along, double* thickness) {
  std::vector<WallSegment> result;
  int cuts = 0;
  for (const WallSegment& wall : walls) {
    const Eigen::Vector2d d = wall.b - wall.a;
    const double length = d.norm();
    const Eigen::Vector2d u = d / length;
    const Eigen::Vector2d rel = door.center - wall.a;
    const double s = rel.dot(u);
    const double offset = std::abs(rel.x() * u.y() - rel.y() * u.x());
    if (offset > 0.5 * wall.thickness + 0.05 || s < 0.0 || s > length) {
      result.push_back(wall);
      continue;
    }
    ++cuts;
    *along = u;
    *thickness = wall.thickness;
    const double s0 = s - 0.5 * door.width;
    const double s1 = s + 0.5 * door.width;
    if (s0 > 1e-3) result.push_back({wall.a, wall.a + u * s0, wall.thickness});
    if (s1 < length - 1e-3) result.push_back({wall.a + u * s1, wall.b, wall.thickness});
  }
  walls = std::move(result);
  return cuts;
}

void ParseDoors(YamlFields& top, World& world) {
  const YAML::Node list = RequireList(top, "doors", false);
  for (std::size_t i = 0; list && i < list.size(); ++i) {
    YamlFields f(list[i], Index("doors", i), top.file());
    Door door;
    door.room_number = f.String("room");
    door.center = f.Vector("center", 2);
    door.width = f.Double("width", 0.9);
    door.plate_facing_yaw = DegToRad(f.Double("plate_facing_deg"));
    door.plate_height = f.Double("plate_height", 1.5);
    f.Finish();
    if (!(door.width > 0.2)) f.Fail(list[i]["width"], "width", "must be > 0.2 m");
    bool known_room = false;
    for (const Room& room : world.rooms) known_room = known_room || room.number == door.room_number;
    if (!known_room) f.Fail(list[i]["room"], "room", "no room numbered '" + door.room_number + "' in rooms");
    Eigen::Vector2d along(1.0, 0.0);
    double thickness = 0.1;
    if (CutDoorOpening(door, world.walls, &along, &thickness) == 0) {
      f.Fail(list[i]["center"], "center", "the door centre is not on any wall");
    }
    if (door.plate_height <= 0.0 || door.plate_height >= world.wall_height) {
      f.Fail(list[i]["plate_height"], "plate_height", "must be between the floor and the wall height");
    }
    // The plate hangs on the wall face the plate looks out of, 0.25 m beside the opening.
    const Eigen::Vector2d normal(std::cos(door.plate_facing_yaw), std::sin(door.plate_facing_yaw));
    const Eigen::Vector2d c = door.center + along * (0.5 * door.width + 0.25) +
                              normal * (0.5 * thickness + 0.5 * door.plate_size.x() + 0.005);
    door.plate_center = Eigen::Vector3d(c.x(), c.y(), door.plate_height);
    world.doors.push_back(std::move(door));
  }
}

void ParseObjects(YamlFields& top, World& world) {
  const YAML::Node list = RequireList(top, "objects", false);
  for (std::size_t i = 0; list && i < list.size(); ++i) {
    YamlFields f(list[i], Index("objects", i), top.file());
    WorldObject object;
    object.id = static_cast<int>(i);
    object.class_name = f.String("class");
    object.class_id = OfficialCocoClassId(object.class_name).value_or(-1);
    if (object.class_id < 0) {
      f.Fail(list[i]["class"], "class", "'" + object.class_name + "' is not a COCO class name (e.g. tv, couch, dining table)");
    }
    object.position = f.Vector("position", 3);
    object.yaw = DegToRad(f.Double("yaw_deg", 0.0));
    object.size = f.Vector("size", 3);
    f.Finish();
    if (!(object.size.minCoeff() > 0.0)) f.Fail(list[i]["size"], "size", "every side must be > 0");
    if (object.position.z() < 0.0 || object.position.z() + object.size.z() > world.wall_height) {
      f.Fail(list[i]["position"], "position", "the box must lie between the floor and the ceiling (z is the bottom face)");
    }
    world.objects.push_back(std::move(object));
  }
}

Route ParseRouteNode(const YAML::Node& node, const std::string& path, const std::string& file) {
  YamlFields f(node, path, file);
  Route route;
  route.start_yaw = DegToRad(f.Double("start_yaw_deg", 0.0));
  route.waypoints = internal::NodePoints(f.Required("waypoints"), 2, file, f.FieldPath("waypoints"));
  f.Finish();
  return route;
}

YAML::Node ParseYaml(std::string_view text, const std::string& file_name) {
  try {
    return YAML::Load(std::string(text));
  } catch (const YAML::ParserException& e) {
    throw SemnavError(MakeError(ErrorCode::kParseError, e.msg).WithFile(file_name).WithLine(e.mark.line + 1));
  }
}

World ParseWorldOrThrow(std::string_view yaml_text, const std::string& file_name) {
  const YAML::Node root = ParseYaml(yaml_text, file_name);
  YamlFields top(root, "", file_name);
  World world;
  world.source_file = file_name;
  world.name = top.String("name", "world");
  world.wall_height = top.Double("wall_height", 2.5);
  if (!(world.wall_height > 0.5)) top.Fail(root["wall_height"], "wall_height", "must be > 0.5 m");
  ParseWalls(top, world);
  ParseRooms(top, world);
  ParseDoors(top, world);
  ParseObjects(top, world);
  internal::ParseRobot(top.Optional("robot"), file_name, world.robot);
  internal::ParseSensors(top.Optional("sensors"), file_name, world);
  const Route route = ParseRouteNode(top.Required("route"), "route", file_name);
  world.route = route.waypoints;
  world.start_yaw = route.start_yaw;
  top.Finish();
  return world;
}

}  // namespace

const Room* World::RoomAt(const Eigen::Vector2d& p) const {
  for (const Room& room : rooms) {
    if (PolygonContains(room.polygon, p)) return &room;
  }
  return nullptr;
}

Result<World> ParseWorld(std::string_view yaml_text, const std::string& file_name) {
  try {
    return ParseWorldOrThrow(yaml_text, file_name);
  } catch (const SemnavError& e) {
    return e.error();
  }
}

Result<World> LoadWorld(const std::filesystem::path& path) {
  Result<std::string> text = ReadFile(path);
  if (!text.ok()) return text.error();
  return ParseWorld(*text, path.string());
}

Result<Route> ParseRoute(std::string_view yaml_text, const std::string& file_name) {
  try {
    return ParseRouteNode(ParseYaml(yaml_text, file_name), "", file_name);
  } catch (const SemnavError& e) {
    return e.error();
  }
}

Result<Route> LoadRoute(const std::filesystem::path& path) {
  Result<std::string> text = ReadFile(path);
  if (!text.ok()) return text.error();
  return ParseRoute(*text, path.string());
}

std::string_view BuiltinWorldYaml() { return internal::kBuiltinWorldYamlText; }

Result<World> LoadBuiltinWorld() { return ParseWorld(BuiltinWorldYaml(), kBuiltinWorldName); }

}  // namespace semnav::sim
