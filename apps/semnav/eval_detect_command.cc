// `semnav eval-detect --model CARD --images DIR --labels DIR`: runs a detector over labelled images
// (YOLO-format labels, COCO-80 ids) and prints per-class precision / recall at IoU 0.5 and mAP@0.5.

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "command.h"
#include "semnav/core/atomic_file.h"
#include "semnav/core/coco_classes.h"
#include "semnav/perception/detection_eval.h"
#include "semnav/perception/detector.h"
#include "semnav/perception/image_inputs.h"
#include "semnav/perception/latency.h"

namespace semnav::cli {
namespace {

namespace fs = std::filesystem;
using namespace semnav::perception;

struct EvalArgs {
  std::string model;
  std::string images;
  std::string labels;
  std::string json;
  int threads = 0;
  double score_threshold = NAN;
  double iou = 0.5;
};

// labels/classes.txt names the label ids when present; otherwise they are COCO-80 ids.
std::vector<std::string> LabelClassNames(const fs::path& labels) {
  if (fs::is_regular_file(labels / "classes.txt")) return ReadClassNames(labels / "classes.txt").ValueOrThrow();
  std::vector<std::string> names;
  for (std::string_view n : CocoClassNames()) names.emplace_back(n);
  return names;
}

void PrintEvaluation(const DetectionEvaluation& e, const std::string& model, double iou) {
  fmt::print("{:<16} {:>4} {:>5} {:>4} {:>9} {:>7} {:>6}\n", "class", "GT", "dets", "TP", "precision", "recall", "AP");
  int ground_truth = 0;
  int classes = 0;
  for (const ClassEvaluation& c : e.classes) {
    fmt::print("{:<16} {:>4} {:>5} {:>4} {:>9.3f} {:>7.3f} {:>6.3f}\n", c.name, c.ground_truth, c.detections,
               c.true_positives, c.precision, c.recall, c.average_precision);
    ground_truth += c.ground_truth;
    classes += c.ground_truth > 0 ? 1 : 0;
  }
  fmt::print("semnav eval-detect: {}: mAP@{:.2f} = {:.4f} over {} classes ({} images, {} ground-truth boxes; {} boxes of "
             "classes the model lacks skipped)\n",
             model, iou, e.mean_average_precision, classes, e.images, ground_truth, e.skipped_ground_truth);
}

int RunEval(const EvalArgs& args) {
  DetectorOptions options;
  options.num_threads = args.threads;
  if (!std::isnan(args.score_threshold)) options.score_threshold = static_cast<float>(args.score_threshold);
  auto detector = LoadDetector(args.model, options).ValueOrThrow();
  const std::vector<std::string> label_names = LabelClassNames(args.labels);
  DetectionEvaluatorOptions eval_options;
  eval_options.iou_threshold = static_cast<float>(args.iou);
  eval_options.model_classes = {detector->class_names().begin(), detector->class_names().end()};
  DetectionEvaluator evaluator(eval_options);
  LatencySummary latency;
  int unlabelled = 0;
  for (const ImageInput& input : ListImageInputs(args.images).ValueOrThrow()) {
    const fs::path label = fs::path(args.labels) / (input.path.stem().string() + ".txt");
    if (!fs::is_regular_file(label)) {
      ++unlabelled;
      continue;
    }
    const cv::Mat image = ReadImage(input.path).ValueOrThrow();
    const auto truth = ReadYoloLabelFile(label, image.cols, image.rows, label_names).ValueOrThrow();
    const DetectionFrame frame = detector->Detect(image).ValueOrThrow();
    latency.Add(frame.timing);
    evaluator.AddImage(frame.detections, truth);
  }
  if (latency.frames() == 0) {
    throw SemnavError(MakeError(ErrorCode::kNotFound, "no image has a label file <stem>.txt here")
                          .WithFile(args.labels));
  }
  const DetectionEvaluation e = evaluator.Finish();
  PrintEvaluation(e, detector->card().name, args.iou);
  if (unlabelled > 0) fmt::print("({} image(s) without a label file skipped)\n", unlabelled);
  fmt::print("latency: {}\n", latency.OneLine());
  if (!args.json.empty()) {
    nlohmann::ordered_json j = {{"model", detector->card().name},
                                {"iou_threshold", args.iou},
                                {"map", e.mean_average_precision},
                                {"images", e.images},
                                {"classes", nlohmann::ordered_json::array()}};
    for (const ClassEvaluation& c : e.classes) {
      j["classes"].push_back({{"class", c.name}, {"ground_truth", c.ground_truth}, {"detections", c.detections},
                              {"true_positives", c.true_positives}, {"precision", c.precision}, {"recall", c.recall},
                              {"ap", c.average_precision}});
    }
    WriteFileAtomically(args.json, j.dump(1) + "\n").ThrowIfError();
  }
  return kExitOk;
}

SEMNAV_COMMAND(CommandSpec{
    "eval-detect", "Per-class precision / recall at IoU 0.5 and mAP@0.5 of a detector on labelled images",
    [](CLI::App& app) -> std::function<int()> {
      auto args = std::make_shared<EvalArgs>();
      app.add_option("--model", args->model, "Model card (models/*.yaml)")->required();
      app.add_option("--images", args->images, "Folder of images")->required();
      app.add_option("--labels", args->labels, "Folder of YOLO label files <image stem>.txt (COCO-80 ids)")->required();
      app.add_option("--json", args->json, "Also write the table as JSON");
      app.add_option("--threads", args->threads, "OpenCV threads (0 = OpenCV's default)")->check(CLI::NonNegativeNumber);
      app.add_option("--score-threshold", args->score_threshold,
                     "Override the card's score threshold (lower it, e.g. 0.05, for a fuller PR curve)");
      app.add_option("--iou", args->iou, "IoU for a match")->check(CLI::Range(0.05, 1.0));
      return [args] { return RunEval(*args); };
    }});

}  // namespace
}  // namespace semnav::cli
