#include "demo_report.h"

#include <fmt/format.h>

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
  const bool near_object = o.result->target.is_room || o.goal_to_object_m <= kGoalToObjectLimit;
  return o.drive.arrived && o.goal_clearance_m + 0.5 * cell >= psi && near_object;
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
  md += "## Time per stage (wall clock)\n\n| stage | s |\n|---|---|\n";
  md += fmt::format("| simulate | {:.2f} |\n| SLAM | {:.2f} |\n| project + fuse | {:.2f} |\n| bundle | {:.2f} |\n"
                    "| commands + driving | {:.2f} |\n| **total** | **{:.2f}** |\n\n",
                    timings.simulate, timings.slam, timings.mapping, timings.bundle, timings.navigate, timings.total);
  md += "## SLAM against ground truth\n\nPosition error at every scan (SLAM map frame anchored on the first "
        "ground-truth pose, no fitting).\n\n| | mean (m) | RMS (m) | max (m) | final (m) | mean yaw (deg) |\n"
        "|---|---|---|---|---|---|\n";
  for (const auto& [name, e] : {std::pair{"SLAM (default mode)", slam.slam_errors}, std::pair{"raw wheel odometry", slam.odometry_errors}}) {
    md += fmt::format("| {} | {:.3f} | {:.3f} | {:.3f} | {:.3f} | {:.2f} |\n", name, e.mean_m, e.rms_m, e.max_m, e.final_m,
                      e.mean_yaw_deg);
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
                      for (const auto& p : mapping.rooms.door_plates) numbers += (numbers.empty() ? "" : ", ") + p.number;
                      return numbers;
                    }(),
                    mapping.rejected_plates.size());
  md += fmt::format("## Commands\n\nRobot radius / safety distance psi = {:.2f} m. Goal checks: >= psi from every "
                    "occupied cell, <= 1 m from the named object's true footprint; the simulated robot then drives "
                    "the path in the true world.\n\n"
                    "| command | target | path (m) | plan (ms) | goal clearance (m) | goal to object (m) | drive | min clearance (m) | ok | picture |\n"
                    "|---|---|---|---|---|---|---|---|---|---|\n",
                    psi);
  for (const auto& o : outcomes) {
    if (!o.result) {
      md += fmt::format("| {} | **failed**: {} | | | | | | | no | |\n", o.command, o.error);
      continue;
    }
    const auto& r = *o.result;
    md += fmt::format("| {} | {} | {:.2f} | {:.1f} | {:.2f} | {} | {} ({:.2f} m, {:.0f} s) | {:.2f} | {} | {} |\n", o.command,
                      TargetName(r), r.path.length_m, r.planning_ms, o.goal_clearance_m,
                      r.target.is_room ? "(room)" : fmt::format("{:.2f}", o.goal_to_object_m),
                      o.drive.arrived ? "arrived" : "not arrived", o.drive.final_distance_m, o.drive.seconds,
                      o.drive.min_clearance_m, CommandSucceeded(o, psi) ? "yes" : "no", o.picture);
  }
  md += "\nWhy each target:\n\n";
  for (const auto& o : outcomes) {
    if (o.result) md += fmt::format("- \"{}\": {}\n", o.command, o.result->target.reason);
  }
  md += "\nFiles: map.yaml + map.pgm (map_server), objects.json, rooms.json, semantic_map.png, command_N.png, "
        "dataset/ (the simulated run).\n";
  return md;
}

std::string FormatSummary(const SlamStage& slam, const objects::Evaluation& evaluation,
                          const std::vector<CommandOutcome>& outcomes, const Timings& timings,
                          const std::filesystem::path& out) {
  int ok = 0;
  for (const auto& o : outcomes) ok += o.result && o.drive.arrived ? 1 : 0;
  return fmt::format(
      "demo: SLAM mean error {:.3f} m (odometry {:.3f} m); object map precision {:.1f} % recall {:.1f} %, median "
      "error {:.3f} m; {}/{} commands reached their goal; {:.1f} s in total\n"
      "demo: wrote {}/report.md\n",
      slam.slam_errors.mean_m, slam.odometry_errors.mean_m, 100.0 * evaluation.overall.precision(),
      100.0 * evaluation.overall.recall(), evaluation.median_error, ok, outcomes.size(), timings.total, out.string());
}

}  // namespace semnav::cli::demo
