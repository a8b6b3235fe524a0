// Seed 002's mapping protocol in the simulator: the built-in office, 10 seeds, monocular (floor ray
// casting with the plotting rules) and RGB-D (depth lookup; optionally the box point cloud), each
// with seed 002's 15 cm rule (`naive`) and semnav's fusion; precision / recall (seed 002 table 4) and
// position errors against the ground truth, per-seed mean and worst, the projection + fusion time per
// frame, and (--diagnose) where the errors come from (object_map_diagnosis.h).
//
// Scoring per run: mapped objects are matched against every object of ground_truth/objects.json (a
// correct object is never a false positive): TP = matched mapped objects, FP = the others. Recall is
// reported over nested sets of ground-truth objects (RecallSet below): "seen" (the detector found it
// at least once under its own class), "placeable" (of those, at least one such detection projected
// to a world point), "world" (every object, seen or not) and "any label" (detected at least once
// under any label: seen plus the objects only ever detected as a similar class). For the monocular
// camera the subset is floor-standing objects (seed 002 maps objects on the floor; the ground-plane
// assumption cannot place a cup on a table); detections of other objects still go into the map, so
// if they become objects they count against precision unless they match one.
//
// Runs: per projection mode `naive` (seed 002's 15 cm rule) and `semnav`; for monocular also
// `semnav/002`, semnav's fusion on seed 002's plotting rules (bottom third, 80 px margins), while
// `semnav` there uses semnav's own rules (projection::PlottingRules::kSemnav: the floor below the
// horizon to 6 m, box-relative pixel noise, implied-size check). `naive` always has seed 002's rules.
// The "placeable" set is per run (it depends on the plotting rules).
//
// The simulator: since 2026-12-14 the built-in world's monocular camera is at 0.9 m (was 0.5 m, tilt
// 15 deg as before), 320x240 at 4 Hz (was 640x480 at 2 Hz, same field of view), and each camera has
// its own detector random stream, so these figures are not comparable with earlier ones.
// Measured 2026-12-14, 08:55 UTC (`object_map_benchmark --seeds 10 --work /tmp/omb_v4 --diagnose`;
// held-out: `--seeds 5 --first-seed 11`), precision (worst seed) / recall seen, median error:
//   seeds 1-10   rgbd semnav 96.8 % (94.9) / 96.8 % (756/781), 0.066 m;  rgbd naive 10.8 % / 97.8 %
//                mono semnav 97.9 % (92.7) / 95.0 % (518/545), 0.096 m;  mono semnav/002 89.3 / 62.6 %;
//                mono naive 8.3 % / 79.3 % seen (96.8 % of its 442 placeable)
//   seeds 11-15  rgbd semnav 97.4 % (96.1) / 96.2 % (376/391), 0.064 m;  mono semnav 95.2 % (89.7) /
//                94.9 % (260/274), 0.100 m;  mono naive 8.7 % / 82.1 % seen (97.8 % placeable)
// Before this session's changes: rgbd 95.3 / 96.3 % (held-out 95.4 / 96.2), mono 94.4 / 92.7 %
// (held-out 93.0 / 92.3). What moved mono (seeds 1-10, in order): confident blurred detections count
// as sharp (blur_confident_score 0.7; 0.6-0.75 alike), the blurred-chain grant off, blur from
// 0.3 rad/s: 95.6 / 94.7 % (rgbd 96.5 / 96.5 %); the centre shift integrated over the unknown yaw:
// 96.1 / 95.0 % (rgbd 96.8 / 96.8 %, median 0.056 -> 0.066 m); gross-error hypotheses absorbed into
// the better-seen object they gate with: 98.1 / 94.9 %; the floor ray's side-cut width as a lower
// bound: 97.9 / 95.0 % (held-out 95.6 / 94.2 -> 95.2 / 94.9 %). Earlier: the bottom-border rule
// (bottom_margin_px), the 4 Hz camera, absorb_gross_errors for observations.
// Remaining misses (15 seeds): a chair seen once or twice per run (9), a dining table whose views
// are cut by the image's side (11), refrigerators seen 2-8 times with their top cut (13).
// Projection + fusion with 20 detections: 0.14 ms per frame (rgbd, semnav), 0.35 ms (rgbd-cloud).
//
// Usage: object_map_benchmark [--seeds N=10] [--first-seed S=1] [--work DIR=/tmp/semnav_object_map_benchmark] [--world FILE]
//                             [--modes mono,rgbd[,rgbd-cloud]] [--diagnose] [--list] [--timing-only]
//                             [--set key=value,...]   (semnav fusion options, for ablations; ray.KEY:
//                             floor-ray options of the mono `semnav` run)

#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>

#include "object_map_benchmark_args.h"
#include "object_map_diagnosis.h"
#include "semnav/core/frames.h"
#include "semnav/io/map_server.h"
#include "semnav/objects/map_builder.h"
#include "semnav/sim/dataset.h"
#include "semnav/sim/simulator.h"
#include "semnav/sim/world_io.h"

namespace {

using namespace semnav;
using benchmark::g_list;
namespace fs = std::filesystem;

// Recall is reported over three nested sets of ground-truth objects (the subset: every object for
// RGB-D; floor-standing objects for monocular, the ones seed 002's ground-plane method can place):
//   seen       the detector found it at least once under its own class (sim_source "true" or
//              "contact_error"): the camera saw it; the honest denominator;
//   placeable  of those, at least one such detection the projector turned into a world point;
//   world      every object of the subset in the world, seen or not (the route does not pass them all).
struct RecallSet {
  int found = 0, total = 0;
  std::vector<double> per_seed;
};

struct Totals {
  int true_positives = 0, false_positives = 0;
  RecallSet seen, placeable, world, detected;
  std::vector<double> errors;
  std::vector<double> seed_precision;
  double seconds = 0.0;
  int frames = 0;
  benchmark::ErrorCauses causes;
};

struct Truth {
  std::vector<objects::MappedObject> objects;
  std::map<int, int> index_of_id;
  std::vector<char> on_floor;
};

// One fusion run over a dataset: its own map builder (projector + backend), and what its projector
// could place (the "placeable" recall set depends on the plotting rules).
struct Run {
  std::string label;
  std::unique_ptr<objects::MapBuilder> builder;
  double seconds = 0.0;
  std::vector<int> placeable;  // own-class detections this run's projector placed, per object
  std::vector<benchmark::LabelledObservation> labelled;
};

// The robot's rotation rate at frame `i` from the wheel odometry (central difference), what a robot
// knows without ground truth.
double OdometryAngularSpeed(const std::vector<sim::DatasetFrame>& frames, std::size_t i) {
  const std::size_t a = i > 0 ? i - 1 : i;
  const std::size_t b = i + 1 < frames.size() ? i + 1 : i;
  return projection::AngularSpeed(Pose3::FromPose2(frames[a].odometry), Pose3::FromPose2(frames[b].odometry),
                                  frames[b].stamp - frames[a].stamp);
}

Truth LoadTruth(const sim::Dataset& dataset) {
  Truth truth;
  for (const auto& o : sim::LoadGroundTruthObjects(dataset.objects).ValueOrThrow()) {
    truth.index_of_id[o.id] = static_cast<int>(truth.objects.size());
    truth.objects.push_back({std::to_string(o.id), o.class_name, o.position, o.size, o.yaw, 1.0, 0});
    truth.on_floor.push_back(o.position.z() - 0.5 * o.size.z() < 0.01);
  }
  return truth;
}

// Which ground-truth objects of the evaluation subset a run saw (RecallSet).
struct Coverage {
  std::vector<char> subset;
  std::vector<int> seen;  // own-class detections per object
  std::vector<int> detected;  // detections of it under any label (confused ones too)
};

void AddRecall(const std::vector<char>& members, const std::vector<char>& matched, RecallSet& r) {
  int found = 0, total = 0;
  for (std::size_t j = 0; j < members.size(); ++j) {
    if (!members[j]) continue;
    ++total;
    found += matched[j];
  }
  r.found += found;
  r.total += total;
  r.per_seed.push_back(total == 0 ? 1.0 : static_cast<double>(found) / total);
}

void Score(const std::vector<objects::MappedObject>& mapped, const Truth& truth, const Coverage& coverage,
           const Run& run, Totals& t) {
  const std::vector<benchmark::LabelledObservation>& labelled = run.labelled;
  const objects::EvaluationOptions options;
  const objects::Evaluation e = objects::EvaluateObjectMap(mapped, truth.objects, options);
  std::vector<char> matched(truth.objects.size(), 0);
  int tp = 0, fp = 0;
  for (std::size_t i = 0; i < mapped.size(); ++i) {
    if (e.match_of_mapped[i] >= 0) {
      matched[e.match_of_mapped[i]] = 1;
      ++tp;
      continue;
    }
    ++fp;
    const std::string cause = benchmark::FalsePositiveCause(mapped[i], e, truth.objects, labelled, 0.4);
    ++t.causes.false_positives[cause];
    if (g_list) benchmark::ListFalsePositive(mapped[i], cause, labelled, truth.objects);
    ++t.causes.false_positives_by_class[mapped[i].class_name];
  }
  std::vector<char> seen(truth.objects.size(), 0), placeable(truth.objects.size(), 0);
  for (std::size_t j = 0; j < truth.objects.size(); ++j) {
    seen[j] = coverage.subset[j] && coverage.seen[j] > 0;
    placeable[j] = seen[j] && run.placeable[j] > 0;
    if (!seen[j]) continue;
    t.causes.nearest_by_class[truth.objects[j].class_name].push_back(benchmark::NearestSameClass(truth.objects[j], mapped));
    if (matched[j]) continue;
    const std::string cause =
        benchmark::FalseNegativeCause(static_cast<int>(j), mapped, e, truth.objects, options.match_distance);
    if (g_list) {
      benchmark::ListFalseNegative(static_cast<int>(j), cause, coverage.seen[j], run.placeable[j], mapped, labelled,
                                   truth.objects);
    }
    ++t.causes.false_negatives[cause];
    ++t.causes.false_negatives_by_class[truth.objects[j].class_name + " " + cause];
  }
  AddRecall(seen, matched, t.seen);
  AddRecall(placeable, matched, t.placeable);
  AddRecall(coverage.subset, matched, t.world);
  std::vector<char> detected(truth.objects.size(), 0);
  for (std::size_t j = 0; j < detected.size(); ++j) detected[j] = coverage.subset[j] && coverage.detected[j] > 0;
  AddRecall(detected, matched, t.detected);
  t.true_positives += tp;
  t.false_positives += fp;
  t.seed_precision.push_back(tp + fp == 0 ? 1.0 : static_cast<double>(tp) / (tp + fp));
  t.errors.insert(t.errors.end(), e.errors.begin(), e.errors.end());
}

// The runs of one projection mode: seed 002's 15 cm rule and semnav's fusion; for monocular, semnav
// twice: with seed 002's plotting rules (the paper's protocol exactly) and with its own.
std::vector<Run> MakeRuns(objects::ProjectionMode mode) {
  struct Config {
    std::string fusion;
    projection::PlottingRules rules;
    std::string label;
  };
  using projection::PlottingRules;
  std::vector<Config> configs = {{"naive", PlottingRules::kSeed002, "naive"},
                                 {"semnav", PlottingRules::kSemnav, "semnav"}};
  if (mode == objects::ProjectionMode::kMonoFloorRay) {
    configs.push_back({"semnav", PlottingRules::kSeed002, "semnav/002"});
  }
  std::vector<Run> runs;
  for (const Config& c : configs) {
    objects::MapBuilderOptions options;
    options.projection = mode;
    options.fusion = c.fusion;
    projection::ApplyPlottingRules(c.rules, options.floor_ray);
    if (c.label == "semnav") benchmark::ApplyRayOverrides(options.floor_ray);
    objects::AlignVisibilityWithProjection(options);
    benchmark::ApplyOverrides(options.fusion_options.semnav);
    runs.push_back({c.label, objects::MapBuilder::Create(options).ValueOrThrow(), 0.0, {}, {}});
  }
  return runs;
}

// One projection mode on one dataset: every frame is loaded once and fed to every run.
void RunMode(const sim::Dataset& dataset, const Truth& truth, objects::ProjectionMode mode,
             const msg::OccupancyGrid& grid, std::map<std::string, Totals>& totals) {
  const bool mono = mode == objects::ProjectionMode::kMonoFloorRay;
  const bool rgbd = !mono;
  const sim::DatasetCamera& camera = *dataset.camera(mono ? "mono" : "rgbd");
  std::vector<Run> runs = MakeRuns(mode);
  const PinholeCamera pinhole = PinholeCamera::Create(camera.intrinsics).ValueOrThrow();
  const std::size_t n = truth.objects.size();
  Coverage coverage{mono ? truth.on_floor : std::vector<char>(n, 1), std::vector<int>(n, 0), std::vector<int>(n, 0)};
  for (Run& run : runs) run.placeable.assign(n, 0);
  for (std::size_t f = 0; f < camera.frames.size(); ++f) {
    const sim::DatasetFrame& frame = camera.frames[f];
    const auto detections_labelled = sim::LoadDetections(frame.detections).ValueOrThrow();
    std::vector<msg::Detection2D> detections;
    for (const auto& l : detections_labelled) detections.push_back(l.detection);
    msg::DepthImage depth;
    depth.header.stamp = frame.stamp;
    if (rgbd) depth.depth_m = sim::LoadDepthMetres(frame.depth, camera.depth_scale).ValueOrThrow();
    projection::CameraView view{pinhole, WorldFromRobot(frame.T_world_base), camera.T_base_camera};
    view.angular_speed = OdometryAngularSpeed(camera.frames, f);
    for (const auto& l : detections_labelled) {
      const auto id = truth.index_of_id.find(l.sim_object_id);
      const int index = l.sim_object_id >= 0 && id != truth.index_of_id.end() ? id->second : -1;
      const bool own_class = (l.sim_source == "true" || l.sim_source == "contact_error") && index >= 0;
      if (own_class) ++coverage.seen[index];
      if (index >= 0) ++coverage.detected[index];
      for (Run& run : runs) {
        const auto projected = run.builder->Project({l.detection}, view, rgbd ? &depth : nullptr);
        if (projected.empty()) continue;
        if (own_class) ++run.placeable[index];
        run.labelled.push_back({projected.front(), l.sim_source, index, static_cast<int>(f), view.angular_speed});
      }
    }
    for (Run& run : runs) {
      const auto t0 = std::chrono::steady_clock::now();
      run.builder->AddFrame(detections, view, rgbd ? &depth : nullptr, &grid);
      run.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
  }
  for (Run& run : runs) {
    Totals& t = totals[fmt::format("{:<10} {:<10}", objects::ProjectionModeName(mode), run.label)];
    if (g_list) fmt::print(stderr, "{} {}:\n", objects::ProjectionModeName(mode), run.label);
    Score(run.builder->Objects(), truth, coverage, run, t);
    t.seconds += run.seconds;
    t.frames += static_cast<int>(camera.frames.size());
  }
}

std::string ReadText(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

double Worst(const std::vector<double>& v) { return v.empty() ? 0.0 : *std::min_element(v.begin(), v.end()); }

std::string Causes(const std::map<std::string, int>& causes) {
  std::string out;
  for (const auto& [name, count] : causes) out += fmt::format("{}{} {}", out.empty() ? "" : ", ", name, count);
  return out.empty() ? "-" : out;
}

std::string RecallCell(const RecallSet& r) {
  return fmt::format("{:.1f} % ({}/{}; worst seed {:.1f} %)", r.total == 0 ? 100.0 : 100.0 * r.found / r.total, r.found,
                     r.total, 100 * Worst(r.per_seed));
}

void PrintTables(const std::map<std::string, Totals>& totals, int seeds, bool diagnose) {
  fmt::print("Seed 002 protocol, built-in office, {} seeds, match 0.5 m (optimal), ground-truth poses, simulated detections\n"
             "Recall subset: every object (rgbd); floor-standing objects only (mono: the ground-plane method cannot "
             "place a cup on a table). seen = detected at least once under its own class; placeable = of those, at "
             "least one such detection projected to a world point; world = every object of the subset; any label = "
             "detected at least once under any label (confused ones too).\n\n",
             seeds);
  fmt::print("| projection fusion | TP | FP | precision (worst seed) | recall seen | recall placeable | recall world | "
             "recall any label | median err (m) | p95 err (m) | ms / frame |\n|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const auto& [key, t] : totals) {
    const int claimed = t.true_positives + t.false_positives;
    fmt::print("| {} | {} | {} | {:.1f} % ({:.1f} %) | {} | {} | {} | {} | {:.3f} | {:.3f} | {:.3f} |\n", key,
               t.true_positives, t.false_positives, claimed == 0 ? 100.0 : 100.0 * t.true_positives / claimed,
               100 * Worst(t.seed_precision), RecallCell(t.seen), RecallCell(t.placeable), RecallCell(t.world),
               RecallCell(t.detected),
               objects::Percentile(t.errors, 50), objects::Percentile(t.errors, 95), 1e3 * t.seconds / std::max(1, t.frames));
  }
  if (!diagnose) return;
  fmt::print("\n| projection fusion | false positives by cause | by class | false negatives by cause | by class |\n"
             "|---|---|---|---|---|\n");
  for (const auto& [key, t] : totals) {
    fmt::print("| {} | {} | {} | {} | {} |\n", key, Causes(t.causes.false_positives),
               Causes(t.causes.false_positives_by_class), Causes(t.causes.false_negatives),
               Causes(t.causes.false_negatives_by_class));
  }
  fmt::print("\n| projection fusion | per class: seen objects, median / p90 distance to the nearest same-class mapped object (m) |\n|---|---|\n");
  for (const auto& [key, t] : totals) {
    std::string cells;
    for (const auto& [name, d] : t.causes.nearest_by_class) {
      cells += fmt::format("{}{} {}: {:.2f} / {:.2f}", cells.empty() ? "" : "; ", name, d.size(), objects::Percentile(d, 50),
                           objects::Percentile(d, 90));
    }
    fmt::print("| {} | {} |\n", key, cells);
  }
}

// Projection + fusion per frame with 20 detections on a 640x480 depth image (synthetic, timing only).
void Timing() {
  PinholeIntrinsics k{640, 480, 525.0, 525.0, 319.5, 239.5, {}};
  const PinholeCamera camera = PinholeCamera::Create(k).ValueOrThrow();
  msg::DepthImage depth;
  depth.depth_m = cv::Mat(480, 640, CV_32FC1, cv::Scalar(3.0f));
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(60, 580), v(200, 440), s(30, 90), d(1.0, 4.0);
  const char* classes[] = {"chair", "tv", "bottle", "cup", "potted plant"};
  fmt::print("\n| projection | fusion | ms / frame (20 detections, mean of 2000 frames) |\n|---|---|---|\n");
  for (const auto mode : {objects::ProjectionMode::kRgbdLookup, objects::ProjectionMode::kRgbdCloud,
                          objects::ProjectionMode::kMonoFloorRay}) {
    for (const std::string fusion : {"semnav", "naive"}) {
      objects::MapBuilderOptions options;
      options.projection = mode;
      options.fusion = fusion;
      options.floor_ray.bottom_fraction = 1.0;  // every box projects: the worst case
      options.floor_ray.side_margin_px = 0.0;
      objects::AlignVisibilityWithProjection(options);
      auto builder = objects::MapBuilder::Create(options).ValueOrThrow();
      std::vector<msg::Detection2D> boxes(20);
      for (int i = 0; i < 20; ++i) {
        boxes[i].bbox = {u(rng), v(rng), s(rng), s(rng)};
        boxes[i].class_name = classes[i % 5];
        boxes[i].score = 0.8;
        depth.depth_m(cv::Rect(static_cast<int>(boxes[i].bbox.min_x()), static_cast<int>(boxes[i].bbox.min_y()), 20, 20) &
                      cv::Rect(0, 0, 640, 480)).setTo(static_cast<float>(d(rng)));
      }
      const int frames = 2000;
      const auto t0 = std::chrono::steady_clock::now();
      for (int f = 0; f < frames; ++f) {
        const projection::CameraView view{camera, WorldFromRobot(Pose2(0.002 * (f % 100), 0.0, 0.001 * (f % 50))),
                                          CameraMountFromTilt({0.1, 0.0, 0.6}, 0.35)};
        builder->AddFrame(boxes, view, mode == objects::ProjectionMode::kMonoFloorRay ? nullptr : &depth, nullptr);
      }
      const double ms = 1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / frames;
      fmt::print("| {} | {} | {:.3f} |\n", objects::ProjectionModeName(mode), fusion, ms);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  const benchmark::Args args = benchmark::ParseArgs(argc, argv);
  if (!args.timing_only) {
    const std::string yaml = args.world.empty() ? std::string(sim::BuiltinWorldYaml()) : ReadText(args.world);
    const sim::World world = sim::ParseWorld(yaml, args.world.empty() ? "builtin" : args.world.string()).ValueOrThrow();
    std::map<std::string, Totals> totals;
    for (int seed = args.first_seed; seed < args.first_seed + args.seeds; ++seed) {
      sim::SimulatorOptions options;
      options.seed = static_cast<std::uint64_t>(seed);
      if (!args.world.empty()) {  // experiments with another world: only what the modes read
        options.write_rgb = false;
        options.mono = std::count(args.modes.begin(), args.modes.end(), objects::ProjectionMode::kMonoFloorRay) > 0;
        options.rgbd = std::count(args.modes.begin(), args.modes.end(), objects::ProjectionMode::kMonoFloorRay) <
                       static_cast<std::ptrdiff_t>(args.modes.size());
      }
      const fs::path out = args.work / fmt::format("seed{}", seed);
      if (!fs::exists(out / "dataset.json")) {
        sim::Simulate(world, yaml, options, out).ValueOrThrow();
      }
      const sim::Dataset dataset = sim::LoadDataset(out).ValueOrThrow();
      const msg::OccupancyGrid grid = io::ReadMapServerMap(dataset.map).ValueOrThrow().grid;
      const Truth truth = LoadTruth(dataset);
      for (const auto mode : args.modes) RunMode(dataset, truth, mode, grid, totals);
      fmt::print(stderr, "seed {} done\n", seed);
    }
    PrintTables(totals, args.seeds, args.diagnose);
  }
  if (args.timing) Timing();
  return 0;
}
