// `semnav build-map DATASET --out BUNDLE [--projection rgbd|rgbd-cloud|mono] [--detections sim|CARD]
//  [--poses ground-truth|slam|FILE] [--fusion semnav|naive] [--plotting-rules seed002|semnav] [--every N]`: detections
//  -> world (projection/) ->
// one object per real object (objects/) -> a semantic map bundle (seed 001 eq. 4: grid + objects).
// DATASET is a simulator output (dataset.json, docs/DATASET.md) or a TUM RGB-D folder.

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <map>

#include "build_map_sources.h"
#include "command.h"
#include "semnav/objects/semantic_map_bundle.h"

namespace semnav::cli {
namespace {

namespace fs = std::filesystem;

int RunBuildMap(const BuildMapArgs& args) {
  objects::MapBuilderOptions options;
  auto mode = objects::ParseProjectionMode(args.projection);
  if (!mode) throw SemnavError(Error(mode.error()).WithField("--projection"));
  options.projection = *mode;
  if (args.poses != "ground-truth" && args.poses != "slam" && !fs::is_regular_file(args.poses)) {
    throw SemnavError(MakeError(ErrorCode::kNotFound, "not ground-truth, slam or a trajectory file")
                          .WithFile(args.poses).WithField("--poses"));
  }
  options.fusion = args.fusion;
  const std::string rules = !args.plotting_rules.empty() ? args.plotting_rules
                            : args.fusion == "naive"      ? "seed002"
                                                          : "semnav";
  auto plotting_rules = objects::ParsePlottingRules(rules);
  if (!plotting_rules) throw SemnavError(Error(plotting_rules.error()).WithField("--plotting-rules"));
  projection::ApplyPlottingRules(*plotting_rules, options.floor_ray);
  options.min_score = args.min_score;
  objects::AlignVisibilityWithProjection(options);
  auto builder = OrThrowValue(objects::MapBuilder::Create(options));
  const SourceResult source = RunSource(args, *builder);
  objects::SemanticMapBundle bundle;
  bundle.grid = source.grid;
  bundle.objects.objects = builder->Objects();
  WriteSemanticMapBundle(args.out, bundle).ThrowIfError();
  std::map<std::string, int> per_class;
  for (const auto& o : bundle.objects.objects) ++per_class[o.class_name];
  std::string classes;
  for (const auto& [name, count] : per_class) classes += fmt::format(" {}={}", name, count);
  const auto& stats = builder->stats();
  fmt::print("build-map: {} frames, {} detections, {} projected ({}), fusion {}: {} objects:{}\n", stats.frames,
             stats.detections, stats.observations, args.projection, args.fusion, bundle.objects.objects.size(),
             classes);
  if (source.frames_without_depth > 0) {
    fmt::print("build-map: skipped {} frames without depth (and without detections)\n", source.frames_without_depth);
  }
  fmt::print("bundle: {}/{{map.yaml, map.pgm, objects.json, semantic_map.png}}\n", args.out);
  return kExitOk;
}

SEMNAV_COMMAND(CommandSpec{
    "build-map", "Build a semantic map bundle (grid + objects) from a simulator run or a TUM RGB-D folder",
    [](CLI::App& command) -> std::function<int()> {
      auto args = std::make_shared<BuildMapArgs>();
      command.add_option("DATASET", args->dataset, "Simulator output folder or TUM RGB-D folder")->required();
      command.add_option("--out", args->out, "Bundle folder to write")->required();
      command.add_option("--projection", args->projection, "rgbd | rgbd-cloud | mono");
      command.add_option("--detections", args->detections,
                         "sim (the dataset's detection files) or a model card YAML (run the detector)");
      command.add_option("--poses", args->poses, "ground-truth | slam | a TUM trajectory FILE");
      command.add_option("--fusion", args->fusion, "semnav | naive");
      command.add_option("--plotting-rules", args->plotting_rules,
                         "Monocular floor-ray rules: seed002 (bottom third, 80 px margins) | semnav (whole floor "
                         "below the horizon to 6 m, implied-size check); default semnav, seed002 for --fusion naive");
      command.add_option("--camera", args->camera, "Simulator camera (default: rgbd, or mono for --projection mono)");
      command.add_option("--min-score", args->min_score, "Ignore detections scoring below this");
      command.add_option("--threads", args->threads, "Detector threads (0: OpenCV default)");
      command.add_option("--every", args->every, "Use every Nth camera frame (default 1: all)")
          ->check(CLI::PositiveNumber);
      return [args] { return RunBuildMap(*args); };
    }});

}  // namespace
}  // namespace semnav::cli
