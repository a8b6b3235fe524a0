#include "semnav/nav/target_resolver.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "semnav/nav/class_names.h"

namespace semnav::nav {
namespace {

using Objects = std::vector<const MappedObject*>;

std::string At(const Eigen::Vector3d& p) { return fmt::format("({:.2f}, {:.2f})", p.x(), p.y()); }
std::string Label(const MappedObject& o) { return fmt::format("{} {} at {}", o.class_name, o.id, At(o.position)); }

std::string RoomList(const SemanticMap& map) {
  return map.rooms.empty() ? std::string("none") : fmt::format("{}", fmt::join(map.rooms.Numbers(), ", "));
}

struct Reached {
  GoalCandidate goal;
  double cost = 0.0;
};

// Seed 001 §D goal among the cells the robot can reach; its path cost from the field.
Result<Reached> ReachableGoal(const Costmap& costmap, const CostField& field, const Eigen::Vector2d& center, double yaw,
                              const GoalSearchOptions& options, double object_radius) {
  auto goal = FindGoal(
      costmap, center, yaw, options, [&field](const CellIndex& c) { return field.Reachable(c); }, object_radius);
  if (!goal.ok()) return goal.error();
  return Reached{*goal, field.Cost(goal->cell)};
}

Result<Objects> OnSupport(const Objects& candidates, const SemanticMap& map, const std::string& support_class,
                          const TargetResolverOptions& options) {
  Objects supports;
  for (const MappedObject& o : map.objects) {
    if (o.class_name == support_class) supports.push_back(&o);
  }
  if (supports.empty()) {
    return MakeError(ErrorCode::kNotFound, fmt::format("the map holds no {} for the {} to stand on (it holds: {})",
                                                       support_class, candidates.front()->class_name,
                                                       DescribeClasses(map.objects)));
  }
  Objects kept;
  for (const MappedObject* c : candidates) {
    const bool on = std::any_of(supports.begin(), supports.end(), [&](const MappedObject* s) {
      return std::abs(BottomZ(*c) - TopZ(*s)) <= options.support_height_tolerance &&
             FootprintContains(*s, c->position.head<2>(), options.support_margin);
    });
    if (on) kept.push_back(c);
  }
  if (kept.empty()) {
    return MakeError(ErrorCode::kNotFound, fmt::format("none of the {} {}(s) stands on a {}", candidates.size(),
                                                       candidates.front()->class_name, support_class));
  }
  return kept;
}

// The room an object is in: its polygon, else the room of the nearest door plate.
std::string RoomOf(const MappedObject& o, const SemanticMap& map) {
  if (const RoomEntry* room = map.rooms.RoomAt(o.position.head<2>())) return room->number;
  const DoorPlate* nearest = nullptr;
  for (const DoorPlate& p : map.door_plates) {
    if (!nearest || (p.position - o.position).head<2>().norm() < (nearest->position - o.position).head<2>().norm()) {
      nearest = &p;
    }
  }
  const RoomEntry* entry = nearest ? map.rooms.Find(nearest->number) : nullptr;
  // With polygons the polygon test is authoritative; the plate rule is only for plate-only maps.
  return nearest && (entry == nullptr || entry->polygon.empty()) ? nearest->number : std::string();
}

Result<Objects> InRoom(const Objects& candidates, const SemanticMap& map, const std::string& room) {
  const bool known = map.rooms.Find(room) != nullptr ||
                     std::any_of(map.door_plates.begin(), map.door_plates.end(),
                                 [&](const DoorPlate& p) { return p.number == room; });
  if (!known) {
    return MakeError(ErrorCode::kNotFound, fmt::format("room {} is neither in the room table nor on a door plate "
                                                       "(rooms: {})",
                                                       room, RoomList(map)));
  }
  Objects kept;
  std::vector<std::string> elsewhere;
  for (const MappedObject* c : candidates) {
    const std::string r = RoomOf(*c, map);
    if (r == room) kept.push_back(c);
    else elsewhere.push_back(r.empty() ? "outside the rooms" : "in " + r);
  }
  if (kept.empty()) {
    return MakeError(ErrorCode::kNotFound,
                     fmt::format("no {} in room {} (the map's are: {})", candidates.front()->class_name, room,
                                 fmt::join(elsewhere, ", ")));
  }
  return kept;
}

Result<ResolvedTarget> ResolveObject(const ParsedCommand& command, const SemanticMap& map, const Costmap& costmap,
                                     const CostField& field, const TargetResolverOptions& options) {
  Objects candidates;
  for (const MappedObject& o : map.objects) {
    if (o.class_name == command.class_name) candidates.push_back(&o);
  }
  if (candidates.empty()) {
    return MakeError(ErrorCode::kNotFound, fmt::format("the map holds no {}; it holds: {}", command.class_name,
                                                       DescribeClasses(map.objects)));
  }
  const std::size_t all = candidates.size();
  std::string narrowed;
  if (!command.support_class.empty()) {
    auto on = OnSupport(candidates, map, command.support_class, options);
    if (!on.ok()) return on.error();
    candidates = *on;
    narrowed += " on a " + command.support_class;
  }
  if (!command.room.empty()) {
    auto in = InRoom(candidates, map, command.room);
    if (!in.ok()) return in.error();
    candidates = *in;
    narrowed += " in room " + command.room;
  }
  std::vector<std::pair<const MappedObject*, Reached>> reached;
  std::vector<std::string> failures;
  for (const MappedObject* c : candidates) {
    auto r = ReachableGoal(costmap, field, c->position.head<2>(), c->yaw, options.goal, 0.5 * c->size.head<2>().norm());
    if (r.ok()) reached.emplace_back(c, *r);
    else failures.push_back(fmt::format("{}: {}", Label(*c), r.error().message));
  }
  if (reached.empty()) {
    return MakeError(ErrorCode::kGoalUnreachable, fmt::format("no {}{} can be reached: {}", command.class_name,
                                                              narrowed, fmt::join(failures, "; ")));
  }
  std::stable_sort(reached.begin(), reached.end(),
                   [](const auto& a, const auto& b) { return a.second.cost < b.second.cost; });
  const auto& [best, goal] = reached.front();
  ResolvedTarget target{false, best->id, best->class_name, "", best->position, goal.goal, goal.cost, ""};
  std::string why;
  if (all == 1) {
    why = fmt::format("the only {} in the map", best->class_name);
  } else if (candidates.size() == 1) {
    why = fmt::format("the only one of {} {}{}", all, PluralOf(best->class_name), narrowed);
  } else {
    std::vector<std::string> others;
    for (std::size_t i = 1; i < reached.size(); ++i) {
      others.push_back(fmt::format("{} {:.1f} m", reached[i].first->id, reached[i].second.cost));
    }
    for (const std::string& f : failures) others.push_back(f);
    why = fmt::format("the nearest by path of {} {}{} ({:.1f} m; others: {})", candidates.size(),
                      PluralOf(best->class_name), narrowed, goal.cost, fmt::join(others, ", "));
  }
  target.reason = fmt::format("{}: {}; goal {:.2f} m from it ({})", Label(*best), why, goal.goal.distance_to_object,
                              goal.goal.method);
  return target;
}

Result<ResolvedTarget> ResolveRoom(const ParsedCommand& command, const SemanticMap& map, const Costmap& costmap,
                                   const CostField& field, const TargetResolverOptions& options) {
  ResolvedTarget target;
  target.is_room = true;
  target.room = command.room;
  for (const DoorPlate& plate : map.door_plates) {
    if (plate.number != command.room) continue;
    auto r = ReachableGoal(costmap, field, plate.position.head<2>(), plate.facing_yaw, options.goal,
                           /*object_radius=*/0.3);  // the plate on its wall, give or take its read error
    if (!r.ok()) return Error(r.error()).WithField("room " + command.room);
    target.class_name = "door plate";
    target.position = plate.position;
    target.goal = r->goal;
    target.path_cost = r->cost;
    target.reason = fmt::format("room {}: its door plate at {} (read {} of {} times, checked against the room table); "
                                "goal {:.2f} m in front of it",
                                command.room, At(plate.position), plate.votes, plate.reads, r->goal.distance_to_object);
    return target;
  }
  const RoomEntry* room = map.rooms.Find(command.room);
  if (room == nullptr || room->polygon.empty()) {
    return MakeError(
        ErrorCode::kNotFound,
        fmt::format("room {}: no door plate was read for it and the map has no outline of it (rooms in the "
                    "table: {})",
                    command.room, RoomList(map)));
  }
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& p : room->polygon) centroid += p / static_cast<double>(room->polygon.size());
  GoalSearchOptions inside = options.goal;
  inside.max_ring_radius = std::max(inside.max_ring_radius, 10.0);
  auto goal = FindGoal(costmap, centroid, 0.0, inside, [&](const CellIndex& c) {
    return field.Reachable(c) && PolygonContains(room->polygon, costmap.CellCenter(c));
  }, /*object_radius=*/std::numeric_limits<double>::infinity());  // a room centre need not be visible
  if (!goal.ok()) return Error(goal.error()).WithField("room " + command.room);
  target.class_name = "room";
  target.position = Eigen::Vector3d(centroid.x(), centroid.y(), 0.0);
  target.goal = *goal;
  target.path_cost = field.Cost(goal->cell);
  target.reason = fmt::format("room {}: no door plate read; the reachable point inside its outline nearest its centre",
                              command.room);
  return target;
}

}  // namespace

Status TargetResolverOptions::Validate() const {
  if (Status s = goal.Validate(); !s.ok()) return s;
  if (!(support_height_tolerance >= 0.0)) {
    return MakeError(ErrorCode::kInvalidArgument, "must be >= 0").WithField("support_height_tolerance");
  }
  if (!(support_margin >= 0.0)) {
    return MakeError(ErrorCode::kInvalidArgument, "must be >= 0").WithField("support_margin");
  }
  return Status::Ok();
}

std::string DescribeClasses(const std::vector<MappedObject>& objects) {
  if (objects.empty()) return "no objects";
  std::map<std::string, int> counts;
  for (const MappedObject& o : objects) ++counts[o.class_name];
  std::vector<std::pair<std::string, int>> sorted(counts.begin(), counts.end());
  std::stable_sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  std::vector<std::string> parts;
  for (const auto& [name, n] : sorted) parts.push_back(n == 1 ? name : fmt::format("{} x{}", name, n));
  return fmt::format("{}", fmt::join(parts, ", "));
}

Result<ResolvedTarget> ResolveTarget(const ParsedCommand& command, const SemanticMap& map, const Costmap& costmap,
                                     const CostField& field, const TargetResolverOptions& options) {
  if (Status s = options.Validate(); !s.ok()) return s.error();
  return command.kind == ParsedCommand::Kind::kRoom ? ResolveRoom(command, map, costmap, field, options)
                                                    : ResolveObject(command, map, costmap, field, options);
}

}  // namespace semnav::nav
