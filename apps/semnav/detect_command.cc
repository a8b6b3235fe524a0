// `semnav detect --model CARD INPUT [--out annotated.png|DIR] [--json FILE]`: runs a detector on an
// image, a folder of images or a TUM RGB-D folder; draws labelled boxes, writes JSON, and ends with
// a one-line latency / FPS summary.

#include <fmt/format.h>

#include <cmath>
#include <opencv2/imgcodecs.hpp>

#include "command.h"
#include "semnav/core/atomic_file.h"
#include "semnav/perception/detection_io.h"
#include "semnav/perception/detector.h"
#include "semnav/perception/image_inputs.h"
#include "semnav/perception/latency.h"

namespace semnav::cli {
namespace {

namespace fs = std::filesystem;
using namespace semnav::perception;

struct DetectArgs {
  std::string model;
  std::string input;
  std::string out;
  std::string json;
  int threads = 0;
  double score_threshold = NAN;
  double nms_threshold = NAN;
  std::vector<std::string> classes;
};

DetectorOptions MakeOptions(int threads, double score, double nms, const std::vector<std::string>& classes) {
  DetectorOptions o;
  o.num_threads = threads;
  if (!std::isnan(score)) o.score_threshold = static_cast<float>(score);
  if (!std::isnan(nms)) o.nms_threshold = static_cast<float>(nms);
  o.allowed_classes = classes;
  return o;
}

struct Annotated {
  fs::path path;
  std::vector<uchar> bytes;
};

// Everything a run produces; written to disk only after every frame succeeded.
struct RunOutputs {
  nlohmann::ordered_json json = nlohmann::ordered_json::array();
  std::vector<Annotated> annotated;
  LatencySummary summary;
  size_t detections = 0;
};

void DetectOne(Detector& detector, const ImageInput& input, const DetectArgs& args, bool single, bool out_is_file,
               RunOutputs* run) {
  msg::Image message;
  message.encoding = "bgr8";
  message.data = ReadImage(input.path).ValueOrThrow();
  if (input.stamp) message.header.stamp = *input.stamp;
  const DetectionFrame frame = detector.Detect(message).ValueOrThrow();
  run->summary.Add(frame.timing);
  run->detections += frame.detections.size();
  run->json.push_back(DetectionFrameToJson(input.path.string(), frame));
  if (single) {
    for (const auto& d : frame.detections) {
      fmt::print("{} {:.2f} [{:.0f}, {:.0f}, {:.0f}, {:.0f}]\n", d.class_name, d.score, d.bbox.min_x(), d.bbox.min_y(),
                 d.bbox.size_x, d.bbox.size_y);
    }
  }
  if (args.out.empty()) return;
  cv::Mat canvas = message.data.clone();
  DrawDetections(canvas, frame.detections);
  Annotated a;
  a.path = out_is_file ? fs::path(args.out) : fs::path(args.out) / (input.path.stem().string() + ".png");
  if (!cv::imencode(a.path.extension().string(), canvas, a.bytes)) {
    throw SemnavError(
        MakeError(ErrorCode::kInvalidArgument, "cannot encode an image of this type").WithFile(a.path.string()));
  }
  run->annotated.push_back(std::move(a));
}

int RunDetect(const DetectArgs& args) {
  auto detector = LoadDetector(args.model, MakeOptions(args.threads, args.score_threshold,
                                                                args.nms_threshold, args.classes)).ValueOrThrow();
  const auto inputs = ListImageInputs(args.input).ValueOrThrow();
  const bool single = inputs.size() == 1;
  const bool out_is_file = !args.out.empty() && single && IsImageFile(args.out) && !fs::is_directory(args.out);
  RunOutputs run;
  for (size_t i = 0; i < inputs.size(); ++i) {
    DetectOne(*detector, inputs[i], args, single, out_is_file, &run);
    if (!single && ((i + 1) % 25 == 0 || i + 1 == inputs.size())) {
      fmt::print(stderr, "[detect] {}/{} images\n", i + 1, inputs.size());
    }
  }
  for (const Annotated& a : run.annotated) {
    WriteFileAtomically(a.path, std::string_view(reinterpret_cast<const char*>(a.bytes.data()), a.bytes.size()))
        .ThrowIfError();
  }
  if (!args.json.empty()) {
    WriteFileAtomically(args.json, (single ? run.json[0] : run.json).dump(1) + "\n").ThrowIfError();
  }
  fmt::print("semnav detect: {}: {} detection(s); {}\n", detector->card().name, run.detections, run.summary.OneLine());
  return kExitOk;
}

SEMNAV_COMMAND(CommandSpec{
    "detect", "Detect objects in an image, a folder of images or a TUM RGB-D folder",
    [](CLI::App& app) -> std::function<int()> {
      auto args = std::make_shared<DetectArgs>();
      app.add_option("--model", args->model, "Model card (models/*.yaml)")->required();
      app.add_option("input", args->input, "An image, a folder of images, or a TUM RGB-D folder (rgb.txt)")->required();
      app.add_option("--out", args->out, "Annotated image (one input) or folder for <name>.png files");
      app.add_option("--json", args->json, "Write detections and per-stage timing as JSON");
      app.add_option("--threads", args->threads, "OpenCV threads (0 = OpenCV's default)")
          ->check(CLI::NonNegativeNumber);
      app.add_option("--score-threshold", args->score_threshold, "Override the card's score threshold");
      app.add_option("--nms-threshold", args->nms_threshold, "Override the card's NMS IoU threshold");
      app.add_option("--classes", args->classes, "Keep only these classes (comma separated COCO names)")
          ->delimiter(',');
      return [args] { return RunDetect(*args); };
    }});

}  // namespace
}  // namespace semnav::cli
