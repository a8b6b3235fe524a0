// `semnav eval-trajectory ESTIMATE GROUND_TRUTH [--max-dt S] [--json]`: absolute trajectory error of
// a TUM trajectory against a TUM ground truth (semnav/slam/trajectory_error.h), raw and after the
// best rigid SE(2) fit; e.g. `semnav slam` on a simulated log against its ground_truth/trajectory.txt.

#include <fmt/format.h>

#include <memory>
#include <nlohmann/json.hpp>

#include "command.h"
#include "semnav/slam/trajectory_error.h"

namespace semnav::cli {
namespace {

struct EvalTrajectoryArgs {
  std::string estimate, truth;
  double max_dt = 1e-3;
  bool json = false;
};

int RunEvalTrajectory(const EvalTrajectoryArgs& args) {
  slam::TrajectoryErrorOptions options;
  options.max_time_difference = args.max_dt;
  auto report = slam::EvaluateTrajectory(slam::ReadTimedTrajectory(args.estimate).ValueOrThrow(),
                                         slam::ReadTimedTrajectory(args.truth).ValueOrThrow(), options);
  if (!report.ok()) throw SemnavError(Error(report.error()).WithFile(args.estimate));
  const slam::TrajectoryErrorReport& r = *report;
  const Pose2& fit = r.T_truth_estimate;
  if (args.json) {
    const auto ms = [](const slam::MeanStd& m) { return nlohmann::json{{"mean", m.mean}, {"std", m.stddev}}; };
    nlohmann::json j = {{"matched", r.matched},
                        {"unmatched", r.unmatched},
                        {"translation_m", ms(r.translation)},
                        {"translation_rmse_m", r.translation_rmse},
                        {"rotation_deg", ms(r.rotation)},
                        {"aligned_translation_m", ms(r.aligned_translation)},
                        {"aligned_translation_rmse_m", r.aligned_translation_rmse},
                        {"aligned_rotation_deg", ms(r.aligned_rotation)},
                        {"alignment", {{"x", fit.x()}, {"y", fit.y()}, {"yaw_deg", RadToDeg(fit.theta())}}}};
    fmt::print("{}\n", j.dump(2));
  } else {
    fmt::print("poses: {} matched, {} without ground truth within {} s\n", r.matched, r.unmatched, args.max_dt);
    fmt::print("raw:     translation {:.4f} +- {:.4f} m (rmse {:.4f}), rotation {:.3f} +- {:.3f} deg\n",
               r.translation.mean, r.translation.stddev, r.translation_rmse, r.rotation.mean, r.rotation.stddev);
    fmt::print("aligned: translation {:.4f} +- {:.4f} m (rmse {:.4f}), rotation {:.3f} +- {:.3f} deg\n",
               r.aligned_translation.mean, r.aligned_translation.stddev, r.aligned_translation_rmse,
               r.aligned_rotation.mean, r.aligned_rotation.stddev);
    fmt::print("alignment (truth <- estimate): x {:.4f} m, y {:.4f} m, yaw {:.3f} deg\n", fit.x(), fit.y(),
               RadToDeg(fit.theta()));
  }
  return kExitOk;
}

SEMNAV_COMMAND(CommandSpec{
    "eval-trajectory", "Absolute trajectory error of a TUM trajectory against a TUM ground truth (raw and SE2-aligned)",
    [](CLI::App& command) -> std::function<int()> {
      auto args = std::make_shared<EvalTrajectoryArgs>();
      command.add_option("ESTIMATE", args->estimate, "estimated TUM trajectory (e.g. from semnav slam)")->required();
      command
          .add_option("GROUND_TRUTH", args->truth,
                      "ground-truth TUM trajectory (e.g. a simulated dataset's ground_truth/trajectory.txt)")
          ->required();
      command.add_option("--max-dt", args->max_dt, "pair poses whose stamps differ by at most this (s)")
          ->check(CLI::NonNegativeNumber);
      command.add_flag("--json", args->json, "print the report as JSON");
      return [args] { return RunEvalTrajectory(*args); };
    }});

}  // namespace
}  // namespace semnav::cli
