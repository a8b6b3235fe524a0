// Seed 002's mapping protocol in the simulator: the built-in office, 10 seeds, monocular (floor ray
// casting with the plotting rules) and RGB-D (depth lookup; optionally the box point cloud), each
// with seed 002's 15 cm rule (`naive`) and semnav's fusion; precision / recall (seed 002 table 4) and
// position errors against the ground truth, per-seed mean and worst, the projection + fusion time per
// frame, and (--diagnose) where the errors come from (object_map_diagnosis.h).
//
// Scoring per run: mapped objects are matched against every object of ground_truth/objects.json (a
// correct object is never a false positive): TP = matched mapped objects, FP = the others. Recall is
// over the objects the run could map: those with at least 3 true detections (sim_source "true") that
// the projector turned into a world point ("mappable"); FN = mappable objects nobody matches, recall
// = found / mappable. For the monocular camera only floor-standing objects are mappable (seed 002
// maps objects on the floor; the ground-plane assumption cannot place a cup on a table); detections of
// other objects still go into the map, so if they become objects they count as false positives.
//
// Measured 2026-12-13 (`object_map_benchmark --seeds 10 --diagnose`, simulator detector of 5ccbf80):
// rgbd semnav precision 93.7 % (worst seed 88.9 %), recall 96.3 % (worst 91.9 %), median error
// 0.053 m; rgbd naive 8.6 % / 98.0 %; mono semnav 36.4 % / 43.8 % over only 16 mappable objects (seed
// 002's plotting rules leave a 0.6-1.1 m floor band for this camera mount); mono naive 8.4 % / 100 %.
//
// Usage: object_map_benchmark [--seeds N=10] [--work DIR=/tmp/semnav_object_map_benchmark]
//                             [--modes mono,rgbd[,rgbd-cloud]] [--diagnose] [--timing-only]
//                             [--set key=value,...]   (semnav fusion options, for ablations)

#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <random>

#include "object_map_diagnosis.h"
#include "semnav/core/frames.h"
#include "semnav/io/map_server.h"
#include "semnav/objects/map_builder.h"
#include "semnav/sim/dataset.h"
#include "semnav/sim/simulator.h"
#include "semnav/sim/world_io.h"

namespace {

using namespace semnav;
namespace fs = std::filesystem;

struct Totals {
  int true_positives = 0, false_positives = 0, false_negatives = 0, mappable = 0;
  std::vector<double> errors;
  std::vector<double> seed_precision, seed_recall;
  double seconds = 0.0;
  int frames = 0;
  benchmark::ErrorCauses causes;
};

struct Truth {
  std::vector<objects::MappedObject> objects;
  std::map<int, int> index_of_id;
  std::vector<char> on_floor;
};

// --set key=value,...: semnav fusion options to vary (ablations); unknown keys are an error.
std::map<std::string, double> g_overrides;

void ApplyOverrides(objects::SemnavFusionOptions& o) {
  const std::map<std::string, double*> keys = {
      {"blur_angular_speed", &o.blur_angular_speed}, {"blur_evidence_weight", &o.blur_evidence_weight},
      {"exclusion_fraction", &o.exclusion_fraction}, {"gate_chi2", &o.gate_chi2},
      {"log_odds_hit", &o.log_odds_hit},             {"log_odds_miss", &o.log_odds_miss},
      {"remove_confirmed_below", &o.remove_confirmed_below}, {"remove_tentative_below", &o.remove_tentative_below},
      {"cross_class_merge_fraction", &o.cross_class_merge_fraction}, {"process_sigma", &o.process_sigma}};
  for (const auto& [key, value] : g_overrides) {
    if (key == "confirm_observations") {
      o.confirm_observations = static_cast<int>(value);
      continue;
    }
    const auto it = keys.find(key);
    if (it == keys.end()) throw std::runtime_error("--set: unknown key " + key);
    *it->second = value;
  }
}

struct Run {
  std::string fusion;
  std::unique_ptr<objects::MapBuilder> builder;
  double seconds = 0.0;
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

void Score(const std::vector<objects::MappedObject>& mapped, const Truth& truth, const std::vector<char>& mappable,
           const std::vector<benchmark::LabelledObservation>& labelled, Totals& t) {
  const objects::EvaluationOptions options;
  const objects::Evaluation e = objects::EvaluateObjectMap(mapped, truth.objects, options);
  std::vector<char> matched(truth.objects.size(), 0);
  int tp = 0, fp = 0, fn = 0, n_mappable = 0;
  for (std::size_t i = 0; i < mapped.size(); ++i) {
    if (e.match_of_mapped[i] >= 0) {
      matched[e.match_of_mapped[i]] = 1;
      ++tp;
      continue;
    }
    ++fp;
    ++t.causes.false_positives[benchmark::FalsePositiveCause(mapped[i], e, truth.objects, labelled, 0.4)];
    ++t.causes.false_positives_by_class[mapped[i].class_name];
  }
  for (std::size_t j = 0; j < truth.objects.size(); ++j) {
    if (!mappable[j]) continue;
    ++n_mappable;
    t.causes.nearest_by_class[truth.objects[j].class_name].push_back(benchmark::NearestSameClass(truth.objects[j], mapped));
    if (matched[j]) continue;
    ++fn;
    ++t.causes.false_negatives[benchmark::FalseNegativeCause(static_cast<int>(j), mapped, e, truth.objects,
                                                             options.match_distance)];
  }
  t.true_positives += tp;
  t.false_positives += fp;
  t.false_negatives += fn;
  t.mappable += n_mappable;
  t.seed_precision.push_back(tp + fp == 0 ? 1.0 : static_cast<double>(tp) / (tp + fp));
  t.seed_recall.push_back(n_mappable == 0 ? 1.0 : static_cast<double>(n_mappable - fn) / n_mappable);
  t.errors.insert(t.errors.end(), e.errors.begin(), e.errors.end());
}

// One projection mode on one run: every frame is loaded once and fed to both fusion backends.
void RunMode(const sim::Dataset& dataset, const Truth& truth, objects::ProjectionMode mode,
             const msg::OccupancyGrid& grid, std::map<std::string, Totals>& totals) {
  const bool mono = mode == objects::ProjectionMode::kMonoFloorRay;
  const bool rgbd = !mono;
  const sim::DatasetCamera& camera = *dataset.camera(mono ? "mono" : "rgbd");
  std::vector<Run> runs;
  for (const std::string fusion : {"naive", "semnav"}) {
    objects::MapBuilderOptions options;
    options.projection = mode;
    options.fusion = fusion;
    objects::AlignVisibilityWithProjection(options);
    ApplyOverrides(options.fusion_options.semnav);
    runs.push_back({fusion, objects::MapBuilder::Create(options).ValueOrThrow()});
  }
  const PinholeCamera pinhole = PinholeCamera::Create(camera.intrinsics).ValueOrThrow();
  std::vector<int> usable_true(truth.objects.size(), 0);
  std::vector<benchmark::LabelledObservation> labelled;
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
      const auto projected = runs.back().builder->Project({l.detection}, view, rgbd ? &depth : nullptr);
      if (projected.empty()) continue;
      const auto id = truth.index_of_id.find(l.sim_object_id);
      const int index = l.sim_object_id >= 0 && id != truth.index_of_id.end() ? id->second : -1;
      if (l.sim_source == "true" && index >= 0) ++usable_true[index];
      labelled.push_back({projected.front(), l.sim_source, index});
    }
    for (Run& run : runs) {
      const auto t0 = std::chrono::steady_clock::now();
      run.builder->AddFrame(detections, view, rgbd ? &depth : nullptr, &grid);
      run.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
  }
  std::vector<char> mappable(truth.objects.size(), 0);
  for (std::size_t j = 0; j < truth.objects.size(); ++j) mappable[j] = usable_true[j] >= 3 && (rgbd || truth.on_floor[j]);
  for (Run& run : runs) {
    Totals& t = totals[fmt::format("{:<10} {:<6}", objects::ProjectionModeName(mode), run.fusion)];
    Score(run.builder->Objects(), truth, mappable, labelled, t);
    t.seconds += run.seconds;
    t.frames += static_cast<int>(camera.frames.size());
  }
}

double Mean(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}
double Worst(const std::vector<double>& v) { return v.empty() ? 0.0 : *std::min_element(v.begin(), v.end()); }

std::string Causes(const std::map<std::string, int>& causes) {
  std::string out;
  for (const auto& [name, count] : causes) out += fmt::format("{}{} {}", out.empty() ? "" : ", ", name, count);
  return out.empty() ? "-" : out;
}

void PrintTables(const std::map<std::string, Totals>& totals, int seeds, bool diagnose) {
  fmt::print("Seed 002 protocol, built-in office, {} seeds, match 0.5 m (optimal), ground-truth poses, simulated detections\n\n", seeds);
  fmt::print("| projection fusion | TP | FP | FN | mappable | precision | recall | precision mean / worst seed | "
             "recall mean / worst seed | median err (m) | p95 err (m) | ms / frame |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const auto& [key, t] : totals) {
    const int claimed = t.true_positives + t.false_positives;
    fmt::print("| {} | {} | {} | {} | {} | {:.1f} % | {:.1f} % | {:.1f} / {:.1f} % | {:.1f} / {:.1f} % | {:.3f} | {:.3f} | {:.3f} |\n",
               key, t.true_positives, t.false_positives, t.false_negatives, t.mappable,
               claimed == 0 ? 100.0 : 100.0 * t.true_positives / claimed,
               t.mappable == 0 ? 100.0 : 100.0 * (t.mappable - t.false_negatives) / t.mappable,
               100 * Mean(t.seed_precision), 100 * Worst(t.seed_precision), 100 * Mean(t.seed_recall),
               100 * Worst(t.seed_recall), objects::Percentile(t.errors, 50), objects::Percentile(t.errors, 95),
               1e3 * t.seconds / std::max(1, t.frames));
  }
  if (!diagnose) return;
  fmt::print("\n| projection fusion | false positives by cause | by class | false negatives by cause |\n|---|---|---|---|\n");
  for (const auto& [key, t] : totals) {
    fmt::print("| {} | {} | {} | {} |\n", key, Causes(t.causes.false_positives), Causes(t.causes.false_positives_by_class),
               Causes(t.causes.false_negatives));
  }
  fmt::print("\n| projection fusion | per class: mappable objects, median / p90 distance to the nearest same-class mapped object (m) |\n|---|---|\n");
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

struct Args {
  int seeds = 10;
  fs::path work = "/tmp/semnav_object_map_benchmark";
  std::vector<objects::ProjectionMode> modes = {objects::ProjectionMode::kMonoFloorRay,
                                                objects::ProjectionMode::kRgbdLookup};
  bool diagnose = false;
  bool timing_only = false;
  bool timing = true;
};

Args ParseArgs(int argc, char** argv) {
  Args args;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "--seeds" && has_value) {
      args.seeds = std::stoi(argv[++i]);
    } else if (a == "--work" && has_value) {
      args.work = argv[++i];
    } else if (a == "--modes" && has_value) {
      args.modes.clear();
      std::string list = argv[++i];
      for (std::size_t start = 0; start <= list.size();) {
        const std::size_t end = std::min(list.find(',', start), list.size());
        args.modes.push_back(objects::ParseProjectionMode(list.substr(start, end - start)).ValueOrThrow());
        start = end + 1;
      }
    } else if (a == "--set" && has_value) {
      const std::string list = argv[++i];
      for (std::size_t start = 0; start < list.size();) {
        const std::size_t end = std::min(list.find(',', start), list.size());
        const std::string item = list.substr(start, end - start);
        const std::size_t eq = item.find('=');
        if (eq == std::string::npos) throw std::runtime_error("--set: expected key=value, got " + item);
        g_overrides[item.substr(0, eq)] = std::stod(item.substr(eq + 1));
        start = end + 1;
      }
    } else if (a == "--diagnose") {
      args.diagnose = true;
    } else if (a == "--no-timing") {
      args.timing = false;
    } else if (a == "--timing-only") {
      args.timing_only = true;
    } else {
      throw std::runtime_error("usage: object_map_benchmark [--seeds N] [--work DIR] [--modes mono,rgbd,rgbd-cloud] "
                               "[--diagnose] [--timing-only] [--set key=value,...]");
    }
  }
  return args;
}

}  // namespace

int main(int argc, char** argv) {
  const Args args = ParseArgs(argc, argv);
  if (!args.timing_only) {
    const sim::World world = sim::LoadBuiltinWorld().ValueOrThrow();
    std::map<std::string, Totals> totals;
    for (int seed = 1; seed <= args.seeds; ++seed) {
      sim::SimulatorOptions options;
      options.seed = static_cast<std::uint64_t>(seed);
      const fs::path out = args.work / fmt::format("seed{}", seed);
      if (!fs::exists(out / "dataset.json")) {
        sim::Simulate(world, std::string(sim::BuiltinWorldYaml()), options, out).ValueOrThrow();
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
