#pragma once

// Which object (or room) a command means, and a reachable goal next to it.
//  * one object of the class -> that one; several -> the one with the cheapest path from the robot
//    (one Dijkstra from the start, cost_field.h, gives every candidate's path cost: not the
//    straight-line distance, which ignores walls);
//  * relations narrow the candidates first: "on the table" = the object's bottom rests on the top of
//    a table box (within support_height_tolerance) and its centre lies on the table's footprint;
//    "in room 805" = inside the room's polygon, or, without polygons, nearest to room 805's door
//    plate among the plates;
//  * a room -> its fused door plate (the goal in front of it, along the plate's facing), or without a
//    plate a reachable cell inside its polygon nearest its centroid;
//  * the goal for an object: seed 001 §D (goal_search.h), restricted to cells reachable from the start.
// Errors say what the map holds when the named class or room is not there.

#include <string>
#include <vector>

#include "semnav/core/error.h"
#include "semnav/nav/command_parser.h"
#include "semnav/nav/cost_field.h"
#include "semnav/nav/costmap.h"
#include "semnav/nav/goal_search.h"
#include "semnav/nav/semantic_map.h"

namespace semnav::nav {

struct TargetResolverOptions {
  GoalSearchOptions goal;
  double support_height_tolerance = 0.12;  // m between the object's bottom and the support's top
  double support_margin = 0.05;            // m added around the support's footprint
  Status Validate() const;
};

struct ResolvedTarget {
  bool is_room = false;
  int id = -1;                 // object id; -1 for a room
  std::string class_name;      // COCO class, or "door plate" / "room" for a room
  std::string room;            // the room number for a room target
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  GoalCandidate goal;
  double path_cost = 0.0;      // cost of the best path to the goal (planner.h model, m)
  std::string reason;          // which object and why, in one sentence or two
};

Result<ResolvedTarget> ResolveTarget(const ParsedCommand& command, const SemanticMap& map, const Costmap& costmap,
                                     const CostField& field, const TargetResolverOptions& options);

// "chair x4, cup x3, tv x2" (most frequent first): for errors and reports.
std::string DescribeClasses(const std::vector<SemanticObject>& objects);

}  // namespace semnav::nav
