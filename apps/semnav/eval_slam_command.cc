// `semnav eval-slam traj.txt RELATIONS [--log LOG] [--json]`: the relations metric of Kümmerle et al.
// 2009 (semnav/slam/relations_metric.h). With --log, relation ends that have no trajectory pose within
// 0.1 s are bridged with the log's raw odometry (ODOM lines, or the FLASER poses if it has none). Also
// prints how well the relations agree with each other where three of them close a triangle.

#include <fmt/format.h>

#include <memory>
#include <nlohmann/json.hpp>

#include "command.h"
#include "semnav/io/carmen_log.h"
#include "semnav/slam/relations_metric.h"

namespace semnav::cli {
namespace {

struct Args {
  std::string trajectory, relations, log;
  bool json = false;
};

std::vector<slam::TimedPose> LogOdometry(const std::string& path) {
  io::CarmenReader reader(path);
  io::CarmenRecord record;
  std::vector<slam::TimedPose> odom, flaser;
  while (reader.Next(&record)) {
    if (record.type == io::CarmenRecordType::kOdometry) {
      odom.push_back({record.odometry.header.stamp.seconds(), record.odometry.pose});
    } else if (record.type == io::CarmenRecordType::kLaser && record.laser.has_pose) {
      flaser.push_back({record.laser.scan.header.stamp.seconds(), record.laser.odom_pose});
    }
  }
  return odom.empty() ? flaser : odom;
}

int Run(const Args& args) {
  const std::vector<slam::TimedPose> trajectory = slam::ReadTimedTrajectory(args.trajectory).ValueOrThrow();
  const auto relations = slam::ReadRelations(args.relations).ValueOrThrow();
  const std::vector<slam::TimedPose> odometry = args.log.empty() ? std::vector<slam::TimedPose>{} : LogOdometry(args.log);
  auto report = slam::EvaluateRelations(trajectory, relations, odometry);
  if (!report.ok()) throw SemnavError(Error(report.error()).WithFile(args.trajectory));
  const slam::RelationsReport& r = *report;
  const slam::RelationsConsistency consistency = slam::CheckRelationsConsistency(relations);
  if (args.json) {
    const auto ms = [](const slam::MeanStd& m) { return nlohmann::json{{"mean", m.mean}, {"std", m.stddev}}; };
    nlohmann::json j = {{"relations", r.relations},
                        {"ends_bridged", r.ends_bridged},
                        {"translation_abs_m", ms(r.translation)},
                        {"translation_sq_m2", ms(r.translation_squared)},
                        {"rotation_abs_deg", ms(r.rotation)},
                        {"rotation_sq_deg2", ms(r.rotation_squared)},
                        {"translation_max_m", r.max_translation},
                        {"relations_consistency",
                         {{"triangles", consistency.triangles},
                          {"closure_translation_m", ms(consistency.translation)},
                          {"closure_rotation_deg", ms(consistency.rotation)},
                          {"per_relation_translation_m", consistency.per_relation_translation()}}}};
    fmt::print("{}\n", j.dump(2));
  } else {
    fmt::print("relations: {} ({} ends bridged with odometry)\n", r.relations, r.ends_bridged);
    fmt::print("absolute translational error: {:.4f} +- {:.4f} m (max {:.3f} m)\n", r.translation.mean,
               r.translation.stddev, r.max_translation);
    fmt::print("squared translational error:  {:.5f} +- {:.5f} m^2\n", r.translation_squared.mean,
               r.translation_squared.stddev);
    fmt::print("absolute rotational error:    {:.3f} +- {:.3f} deg\n", r.rotation.mean, r.rotation.stddev);
    fmt::print("squared rotational error:     {:.3f} +- {:.3f} deg^2\n", r.rotation_squared.mean,
               r.rotation_squared.stddev);
    if (consistency.triangles > 0) {
      fmt::print("relations' own consistency:   {} triangles miss closing by {:.4f} m / {:.3f} deg on average "
                 "(~{:.4f} m per relation if their errors are independent: what even the true trajectory would score on them)\n",
                 consistency.triangles, consistency.translation.mean, consistency.rotation.mean,
                 consistency.per_relation_translation());
    }
  }
  return kExitOk;
}

SEMNAV_COMMAND(CommandSpec{
    "eval-slam", "Score a TUM trajectory against a relations file (Kuemmerle et al. 2009 metric)",
    [](CLI::App& command) -> std::function<int()> {
      auto args = std::make_shared<Args>();
      command.add_option("TRAJECTORY", args->trajectory, "TUM trajectory (timestamp x y z qx qy qz qw)")->required();
      command.add_option("RELATIONS", args->relations, "relations file (t1 t2 dx dy dz droll dpitch dyaw)")->required();
      command.add_option("--log", args->log, "CARMEN log whose raw odometry bridges relation ends without a pose");
      command.add_flag("--json", args->json, "print the report as JSON");
      return [args] { return Run(*args); };
    }});

}  // namespace
}  // namespace semnav::cli
