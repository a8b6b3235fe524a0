// `semnav eval-map BUNDLE GROUND_TRUTH_OBJECTS [--match 0.5] [--greedy]`: seed 002 table 4 (TP, FP,
// FN, precision, recall per class and overall) plus the median and 95th percentile position error.

#include <fmt/format.h>

#include "command.h"
#include "semnav/objects/evaluation.h"
#include "semnav/objects/objects_json.h"

namespace semnav::cli {
namespace {

struct EvalMapArgs {
  std::string bundle;
  std::string ground_truth;
  double match = 0.5;
  bool greedy = false;
  bool xyz = false;
};

int RunEvalMap(const EvalMapArgs& args) {
  namespace fs = std::filesystem;
  objects::EvaluationOptions options;
  options.match_distance = args.match;
  options.optimal = !args.greedy;
  options.planar = !args.xyz;
  if (const std::string problem = options.Validate(); !problem.empty()) {
    throw SemnavError(MakeError(ErrorCode::kInvalidArgument, problem).WithField("--match"));
  }
  // A bundle folder or its objects.json directly.
  const fs::path mapped_path = fs::is_directory(args.bundle) ? fs::path(args.bundle) / "objects.json" : fs::path(args.bundle);
  auto mapped = objects::ReadObjectsJson(mapped_path);
  if (!mapped) throw SemnavError(mapped.error());
  auto truth = objects::ReadObjectsJson(args.ground_truth);
  if (!truth) throw SemnavError(truth.error());
  const objects::Evaluation evaluation = objects::EvaluateObjectMap(mapped->objects, truth->objects, options);
  fmt::print("{} vs {} ({} matching within {} m, {}):\n", mapped_path.string(), args.ground_truth,
             options.optimal ? "optimal" : "greedy", options.match_distance, options.planar ? "xy" : "xyz");
  fmt::print("{}", objects::FormatEvaluationTable(evaluation));
  return kExitOk;
}

SEMNAV_COMMAND(CommandSpec{
    "eval-map", "Score a semantic map's objects against ground truth (seed 002 table 4)",
    [](CLI::App& command) -> std::function<int()> {
      auto args = std::make_shared<EvalMapArgs>();
      command.add_option("BUNDLE", args->bundle, "Bundle folder (or its objects.json)")->required();
      command.add_option("GROUND_TRUTH_OBJECTS", args->ground_truth, "Ground-truth objects.json")->required();
      command.add_option("--match", args->match, "Match distance, metres (default 0.5)");
      command.add_flag("--greedy", args->greedy, "Greedy nearest-first matching instead of optimal");
      command.add_flag("--xyz", args->xyz, "3D distances instead of planar");
      return [args] { return RunEvalMap(*args); };
    }});

}  // namespace
}  // namespace semnav::cli
