// Seed 002's mapping protocol in the simulator: the built-in office, 10 seeds, monocular (floor ray
// casting with the plotting rules) and RGB-D (depth lookup), each with seed 002's 15 cm rule
// (`naive`) and semnav's fusion; precision / recall (seed 002 table 4) and position errors against
// the ground truth, plus the projection + fusion time per frame with 20 detections.
//
// Ground truth per run: mapped objects are matched against every object of ground_truth/objects.json
// (a correct object is never a false positive), but a missed object counts as a false negative only
// if the run could have mapped it, i.e. it had at least 3 true detections (sim_source "true") that the
// projector turned into a world point. For the monocular camera only floor-standing objects count (seed 002 maps objects on the
// floor; its ground-plane assumption cannot place a cup on a table); detections of other objects
// still go into the map, so if they become objects they count as false positives.
// Usage: object_map_benchmark [SEEDS=10] [WORK_DIR=/tmp/semnav_object_map_benchmark] [--timing-only]

#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <random>
#include <set>

#include "semnav/core/frames.h"
#include "semnav/io/map_server.h"
#include "semnav/objects/evaluation.h"
#include "semnav/objects/map_builder.h"
#include "semnav/sim/dataset.h"
#include "semnav/sim/simulator.h"
#include "semnav/sim/world_io.h"

namespace {

using namespace semnav;
namespace fs = std::filesystem;

struct Totals {
  objects::ClassScores scores;
  std::vector<double> errors;
  double seconds = 0.0;
  int frames = 0;
};

std::string ModeKey(objects::ProjectionMode mode, const std::string& fusion) {
  return fmt::format("{:<5} {:<6}", mode == objects::ProjectionMode::kMonoFloorRay ? "mono" : "rgbd", fusion);
}

void RunConfig(const sim::Dataset& dataset, objects::ProjectionMode mode, const std::string& fusion,
               const msg::OccupancyGrid& grid, Totals& totals) {
  const bool mono = mode == objects::ProjectionMode::kMonoFloorRay;
  const sim::DatasetCamera& camera = *dataset.camera(mono ? "mono" : "rgbd");
  objects::MapBuilderOptions options;
  options.projection = mode;
  options.fusion = fusion;
  objects::AlignVisibilityWithProjection(options);
  auto builder = objects::MapBuilder::Create(options).ValueOrThrow();
  const PinholeCamera pinhole = PinholeCamera::Create(camera.intrinsics).ValueOrThrow();
  std::map<int, int> usable_true;  // object id -> true detections that projected
  for (const sim::DatasetFrame& frame : camera.frames) {
    const auto labelled = sim::LoadDetections(frame.detections).ValueOrThrow();
    std::vector<msg::Detection2D> detections;
    for (const auto& l : labelled) detections.push_back(l.detection);
    msg::DepthImage depth;
    if (!mono) depth.depth_m = sim::LoadDepthMetres(frame.depth, camera.depth_scale).ValueOrThrow();
    const projection::CameraView view{pinhole, WorldFromRobot(frame.T_world_base), camera.T_base_camera};
    for (const auto& l : labelled) {
      if (l.sim_source == "true" && !builder->Project({l.detection}, view, mono ? nullptr : &depth).empty()) {
        ++usable_true[l.sim_object_id];
      }
    }
    const auto t0 = std::chrono::steady_clock::now();
    builder->AddFrame(detections, view, mono ? nullptr : &depth, &grid);
    totals.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ++totals.frames;
  }
  std::vector<objects::MappedObject> truth;
  std::vector<char> observable;
  for (const auto& o : sim::LoadGroundTruthObjects(dataset.objects).ValueOrThrow()) {
    const bool on_floor = o.position.z() - 0.5 * o.size.z() < 0.01;
    truth.push_back({std::to_string(o.id), o.class_name, o.position, o.size, o.yaw, 1.0, 0});
    observable.push_back(usable_true[o.id] >= 3 && (!mono || on_floor));
  }
  const objects::Evaluation e = objects::EvaluateObjectMap(builder->Objects(), truth, objects::EvaluationOptions{});
  std::vector<char> matched(truth.size(), 0);
  for (int j : e.match_of_mapped) {
    if (j >= 0) matched[j] = 1;
  }
  for (std::size_t j = 0; j < truth.size(); ++j) {
    if (observable[j] && !matched[j]) ++totals.scores.false_negatives;
  }
  totals.scores.true_positives += e.overall.true_positives;
  totals.scores.false_positives += e.overall.false_positives;
  totals.errors.insert(totals.errors.end(), e.errors.begin(), e.errors.end());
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
  const int seeds = argc > 1 && std::string(argv[1]) != "--timing-only" ? std::stoi(argv[1]) : 10;
  const fs::path work = argc > 2 ? fs::path(argv[2]) : fs::path("/tmp/semnav_object_map_benchmark");
  const bool timing_only = argc > 1 && std::string(argv[argc - 1]) == "--timing-only";
  if (!timing_only) {
    const sim::World world = sim::LoadBuiltinWorld().ValueOrThrow();
    std::map<std::string, Totals> totals;
    for (int seed = 1; seed <= seeds; ++seed) {
      sim::SimulatorOptions options;
      options.seed = static_cast<std::uint64_t>(seed);
      const fs::path out = work / fmt::format("seed{}", seed);
      if (!fs::exists(out / "dataset.json")) {
        sim::Simulate(world, std::string(sim::BuiltinWorldYaml()), options, out).ValueOrThrow();
      }
      const sim::Dataset dataset = sim::LoadDataset(out).ValueOrThrow();
      const msg::OccupancyGrid grid = io::ReadMapServerMap(dataset.map).ValueOrThrow().grid;
      for (const auto mode : {objects::ProjectionMode::kMonoFloorRay, objects::ProjectionMode::kRgbdLookup}) {
        for (const std::string fusion : {"naive", "semnav"}) RunConfig(dataset, mode, fusion, grid, totals[ModeKey(mode, fusion)]);
      }
      fmt::print(stderr, "seed {} done\n", seed);
    }
    fmt::print("Seed 002 protocol, built-in office, {} seeds, match 0.5 m (optimal), ground-truth poses, simulated detections\n\n", seeds);
    fmt::print("| camera fusion | TP | FP | FN | precision | recall | median err (m) | p95 err (m) | ms / frame |\n|---|---|---|---|---|---|---|---|---|\n");
    for (const auto& [key, t] : totals) {
      fmt::print("| {} | {} | {} | {} | {:.1f} % | {:.1f} % | {:.3f} | {:.3f} | {:.3f} |\n", key, t.scores.true_positives,
                 t.scores.false_positives, t.scores.false_negatives, 100 * t.scores.precision(), 100 * t.scores.recall(),
                 objects::Percentile(t.errors, 50), objects::Percentile(t.errors, 95), 1e3 * t.seconds / std::max(1, t.frames));
    }
  }
  Timing();
  return 0;
}
