#pragma once

// What `semnav demo` measured, and its report.md.

#include <filesystem>
#include <optional>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "demo_pipeline.h"
#include "semnav/nav/semantic_map.h"
#include "semnav/sim/simulator.h"

namespace semnav::cli::demo {

// What the command stage reads from the earlier stages.
struct RunContext {
  const sim::World* world = nullptr;
  const grid::OccupancyGrid* map = nullptr;          // the SLAM map
  cv::Mat distance_to_occupied;                      // of `map`, metres
  const nav::SemanticMap* semantic_map = nullptr;    // the bundle as navigation loads it
  std::vector<objects::MappedObject> ground_truth;   // in the map frame
  Pose2 T_world_map;
  DriveContext drive;                                // the true world + the SLAM map's field
  Pose2 true_start;                                  // world frame: where the robot really is
  Pose2 estimated_start;                             // map frame: where SLAM says it is
};

struct CommandOutcome {
  std::string command;
  std::optional<nav::NavigationResult> result;  // empty when the command failed
  std::string error;
  double goal_to_object_m = 0.0;   // goal to the named object's true footprint (a room: its outline)
  double end_to_object_m = 0.0;    // the robot's true final position to the same
  double goal_clearance_m = 0.0;   // goal to the nearest occupied cell of the map
  DriveOutcome drive;
  std::string picture;             // PNG file name in the output folder
};

struct Timings {
  double simulate = 0.0, slam = 0.0, mapping = 0.0, bundle = 0.0, navigate = 0.0, total = 0.0;
};

// Every command found a target and a path, the robot arrived, the goal keeps psi from obstacles
// (half a cell of tolerance) and lies within 1 m of the named object.
bool CommandSucceeded(const CommandOutcome& outcome, double psi);
bool AllCommandsSucceeded(const std::vector<CommandOutcome>& outcomes, double psi);

std::string FormatReport(std::uint64_t seed, const sim::SimulationSummary& simulation, const SlamStage& slam,
                         const MappingStage& mapping, const objects::Evaluation& evaluation,
                         const std::vector<CommandOutcome>& outcomes, const Timings& timings, double psi);

// report.json: the same figures for programs (and the end-to-end test), with every command's
// navigation JSON (nav::NavigationToJson) and T_world_map, so goals can be checked in the world.
std::string FormatReportJson(std::uint64_t seed, const sim::SimulationSummary& simulation, const SlamStage& slam,
                             const MappingStage& mapping, const objects::Evaluation& evaluation,
                             const std::vector<CommandOutcome>& outcomes, const Timings& timings, double psi);

// A few lines for the terminal.
std::string FormatSummary(const SlamStage& slam, const objects::Evaluation& evaluation,
                          const std::vector<CommandOutcome>& outcomes, const Timings& timings,
                          const std::filesystem::path& out, double psi);

}  // namespace semnav::cli::demo
