#include "demo_report.h"

#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>

namespace semnav::cli::demo {
namespace {

constexpr double kGoalToObjectLimit = 1.0;  // m (issue 7)

std::string TargetName(const nav::NavigationResult& r) {
  return r.target.is_room ? "room " + r.target.room : r.target.id + " (" + r.target.class_name + ")";
}

}  // namespace

bool CommandSucceeded(const CommandOutcome& o, double psi) {
  if (!o.result) return false;
  const double cell = 0.05;
  // Map clearance is measured between cell centres: half a cell of tolerance. The drive must not touch
  // anything in the true world (the footprint radius is psi).
  return o.drive.arrived && o.drive.min_clearance_m >= psi && o.goal_clearance_m + 0.5 * cell >= psi &&
         o.goal_to_object_m <= kGoalToObjectLimit && o.end_to_object_m <= kGoalToObjectLimit;
}

bool AllCommandsSucceeded(const std::vector<CommandOutcome>& outcomes, double psi) {
  for (const auto& o : outcomes) {
    if (!CommandSucceeded(o, psi)) return false;
  }
  return !outcomes.empty();
}

std::string FormatReport(std::uint64_t seed, const sim::SimulationSummary& simulation, const SlamStage& slam,
                         const MappingStage& mapping, const objects::Evaluation& evaluation,
                         const std::vector<CommandOutcome>& outcomes, const Timings& timings, double psi) {
  std::string md = "# semnav demo report\n\n";
  md += fmt::format("Built-in office world, seed {}. Simulated {:.0f} s, {:.1f} m driven, {} scans, {} RGB-D frames, "
                    "{} simulated detections.\n\n",
                    seed, simulation.simulated_seconds, simulation.distance_m, simulation.scans, simulation.rgbd_frames,
                    simulation.detections);
  md += fmt::format("The simulator ran light (no colour images, a depth PNG only for frames with detections): "
                    "motion {:.2f} s, laser {:.2f} s, render {:.2f} s, detector {:.2f} s, writing {:.2f} s.\n\n",
                    simulation.motion_seconds, simulation.laser_seconds,
                    simulation.render_seconds, simulation.detect_seconds, simulation.write_seconds);
  md += "## Time per stage (wall clock)\n\n| stage | s |\n|---|---|\n";
  md += fmt::format("| simulate | {:.2f} |\n| SLAM | {:.2f} |\n| project + fuse | {:.2f} |\n| bundle | {:.2f} |\n"
                    "| commands + driving | {:.2f} |\n| **total** | **{:.2f}** |\n\n",
                    timings.simulate, timings.slam, timings.mapping, timings.bundle, timings.navigate, timings.total);
  md += "## SLAM against ground truth\n\nPosition error at every scan (SLAM map frame anchored on the first "
        "ground-truth pose, no fitting).\n\n| | mean (m) | RMS (m) | max (m) | final (m) | mean yaw (deg) |\n"
        "|---|---|---|---|---|---|\n";
  for (const auto& [name, e] :
       {std::pair{"SLAM (default mode)", slam.slam_errors}, std::pair{"raw wheel odometry", slam.odometry_errors}}) {
    md += fmt::format("| {} | {:.3f} | {:.3f} | {:.3f} | {:.3f} | {:.2f} |\n", name, e.mean_m, e.rms_m, e.max_m,
                      e.final_m, e.mean_yaw_deg);
  }
  md += fmt::format("\n{} of {} scans integrated.\n\n", slam.integrated_scans, slam.stamps.size());
  md += fmt::format("## Object map\n\n{} frames, {} detections, {} projected, {} objects mapped. Matching within "
                    "0.5 m, same class (seed 002 table 4):\n\n```\n{}```\n\n",
                    mapping.frames, mapping.detections, mapping.observations, mapping.objects.size(),
                    objects::FormatEvaluationTable(evaluation));
  md += fmt::format("Door plates: {} accepted ({}), {} readings rejected by the room-number table.\n\n",
                    mapping.rooms.door_plates.size(),
                    [&] {
                      std::string numbers;
                      for (const auto& p : mapping.rooms.door_plates) {
                        numbers += (numbers.empty() ? "" : ", ") + p.number;
                      }
                      return numbers;
                    }(),
                    mapping.rejected_plates.size());
  for (const auto& r : mapping.rejected_plates) {
    md += fmt::format("- rejected \"{}\" at ({:.2f}, {:.2f}): {}\n", r.text, r.position.x(), r.position.y(), r.reason);
  }
  if (!mapping.rejected_plates.empty()) md += "\n";
  md += fmt::format(
      "## Commands\n\nRobot radius / safety distance psi = {:.2f} m. Goal checks: >= psi from every "
      "occupied cell of the SLAM map, <= 1 m from the named object's true footprint (a room: its true "
      "outline). The simulated robot then drives the path from where it really is at the end of the route, "
      "steering by its pose in the SLAM map (dead reckoning corrected by matching a simulated scan of the "
      "true world against the map at 5 Hz); it must arrive, end <= 1 m from the named object in reality "
      "and never come closer than psi to anything. Every command starts from that same pose.\n\n"
      "| command | target | path (m) | plan (ms) | goal clearance (m) | goal to object (m) | drive | robot to object "
      "at the end (m) | min clearance on the drive (m) | ok | picture |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|\n",
      psi);
  for (const auto& o : outcomes) {
    if (!o.result) {
      md += fmt::format("| {} | **failed**: {} | | | | | | | | no | |\n", o.command, o.error);
      continue;
    }
    const auto& r = *o.result;
    md += fmt::format(
        "| {} | {} | {:.2f} | {:.1f} | {:.2f} | {:.2f} | {} ({:.0f} s; estimate vs truth {:.2f} m) | {:.2f} | {:.2f} | "
        "{} | {} |\n",
        o.command, TargetName(r), r.path.length_m, r.planning_ms, o.goal_clearance_m, o.goal_to_object_m,
        o.drive.arrived ? "arrived" : "not arrived", o.drive.seconds, o.drive.localisation_error_m, o.end_to_object_m,
        o.drive.min_clearance_m, CommandSucceeded(o, psi) ? "yes" : "no", o.picture);
  }
  md += "\nWhy each target:\n\n";
  for (const auto& o : outcomes) {
    if (o.result) md += fmt::format("- \"{}\": {}\n", o.command, o.result->target.reason);
  }
  md += "\nFiles: map.yaml + map.pgm (map_server), objects.json, rooms.json, semantic_map.png, command_N.png "
        "(the path of command N), report.md, report.json; dataset/ (the simulated run) with --keep-dataset.\n";
  return md;
}

namespace {

nlohmann::json ErrorsJson(const TrajectoryErrors& e) {
  return {{"mean_m", e.mean_m}, {"rms_m", e.rms_m}, {"max_m", e.max_m}, {"final_m", e.final_m},
          {"mean_yaw_deg", e.mean_yaw_deg}};
}

nlohmann::json CommandJson(const CommandOutcome& o, double psi) {
  nlohmann::json j = o.result ? nav::NavigationToJson(*o.result) : nlohmann::json{{"command", o.command}};
  j["error"] = o.error;
  j["goal_clearance_m"] = o.goal_clearance_m;
  // JSON has no infinity: a target with no true object near it is null.
  j["goal_to_object_m"] = std::isfinite(o.goal_to_object_m) ? nlohmann::json(o.goal_to_object_m) : nlohmann::json();
  j["arrived"] = o.drive.arrived;
  j["drive_final_distance_m"] = o.drive.final_distance_m;
  j["drive_localisation_error_m"] = o.drive.localisation_error_m;
  j["drive_end_world"] = {o.drive.final_truth.x(), o.drive.final_truth.y(), o.drive.final_truth.theta()};
  j["end_to_object_m"] = std::isfinite(o.end_to_object_m) ? nlohmann::json(o.end_to_object_m) : nlohmann::json();
  j["drive_min_clearance_m"] = o.drive.min_clearance_m;
  j["drive_seconds"] = o.drive.seconds;
  j["picture"] = o.picture;
  j["ok"] = CommandSucceeded(o, psi);
  return j;
}

}  // namespace

std::string FormatReportJson(std::uint64_t seed, const sim::SimulationSummary& simulation, const SlamStage& slam,
                             const MappingStage& mapping, const objects::Evaluation& evaluation,
                             const std::vector<CommandOutcome>& outcomes, const Timings& timings, double psi) {
  nlohmann::json plates = nlohmann::json::array();
  for (const auto& p : mapping.rooms.door_plates) plates.push_back(p.number);
  nlohmann::json commands = nlohmann::json::array();
  for (const auto& o : outcomes) commands.push_back(CommandJson(o, psi));
  const Pose2& T = slam.T_world_map;
  const nlohmann::json report = {
      {"schema_version", 1},
      {"seed", seed},
      {"psi_m", psi},
      {"T_world_map", {T.x(), T.y(), T.theta()}},
      {"seconds", {{"simulate", timings.simulate}, {"slam", timings.slam}, {"mapping", timings.mapping},
                   {"bundle", timings.bundle}, {"navigate", timings.navigate}, {"total", timings.total}}},
      {"simulation", {{"simulated_seconds", simulation.simulated_seconds}, {"distance_m", simulation.distance_m},
                      {"scans", simulation.scans}, {"rgbd_frames", simulation.rgbd_frames},
                      {"detections", simulation.detections}}},
      {"slam", {{"scans", slam.stamps.size()}, {"integrated_scans", slam.integrated_scans},
                {"error", ErrorsJson(slam.slam_errors)}, {"odometry_error", ErrorsJson(slam.odometry_errors)}}},
      {"object_map", {{"objects", mapping.objects.size()}, {"precision", evaluation.overall.precision()},
                      {"recall", evaluation.overall.recall()}, {"median_error_m", evaluation.median_error},
                      {"p95_error_m", evaluation.p95_error}, {"door_plates", plates},
                      {"rejected_plate_readings", mapping.rejected_plates.size()}}},
      {"commands", commands},
      {"all_ok", AllCommandsSucceeded(outcomes, psi)}};
  return report.dump(2) + "\n";
}

std::string FormatSummary(const SlamStage& slam, const objects::Evaluation& evaluation,
                          const std::vector<CommandOutcome>& outcomes, const Timings& timings,
                          const std::filesystem::path& out, double psi) {
  int ok = 0;
  for (const auto& o : outcomes) ok += CommandSucceeded(o, psi) ? 1 : 0;
  return fmt::format(
      "demo: SLAM mean error {:.3f} m (odometry {:.3f} m); object map precision {:.1f} % recall {:.1f} %, median "
      "error {:.3f} m; {}/{} commands passed (goal >= psi from obstacles, <= 1 m from the target, arrived); {:.1f} s "
      "in total\n"
      "demo: wrote {}/report.md\n",
      slam.slam_errors.mean_m, slam.odometry_errors.mean_m, 100.0 * evaluation.overall.precision(),
      100.0 * evaluation.overall.recall(), evaluation.median_error, ok, outcomes.size(), timings.total, out.string());
}

}  // namespace semnav::cli::demo
