// Detector latency per stage for every model card: ms for pre-processing, inference and
// post-processing, total, FPS, and the (pre + post) / inference share, on 1 and 2 OpenCV threads.
//
//   build/release/detector_benchmark [--models DIR] [--images DIR] [--frames N] [--only NAME]
//
// Run from the repository root (defaults: models/ and ../shared/images). Figures are medians over
// N frames cycling through the images, after 3 warm-up frames. "cpu" is the calling thread's CPU
// time per frame with 1 thread: on a shared, busy machine it is closer to the unloaded wall time.

#include <fmt/format.h>
#include <time.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

#include "semnav/perception/detector.h"
#include "semnav/perception/image_inputs.h"
#include "semnav/perception/latency.h"

namespace {

namespace fs = std::filesystem;
using namespace semnav::perception;

double ThreadCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) * 1e-6;
}

struct Args {
  fs::path models = "models";
  fs::path images = "../shared/images";
  int frames = 24;
  std::string only;
};

Args Parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--models")) a.models = argv[i + 1];
    else if (!std::strcmp(argv[i], "--images")) a.images = argv[i + 1];
    else if (!std::strcmp(argv[i], "--frames")) a.frames = std::max(1, std::atoi(argv[i + 1]));
    else if (!std::strcmp(argv[i], "--only")) a.only = argv[i + 1];
  }
  return a;
}

void RunOne(const fs::path& card, int threads, const std::vector<cv::Mat>& images, int frames) {
  DetectorOptions options;
  options.num_threads = threads;
  auto detector = LoadDetector(card, options);
  if (!detector.ok()) {
    fmt::print("| {} | {} | load failed: {} |\n", card.stem().string(), threads, detector.error().ToString());
    return;
  }
  for (int i = 0; i < 3; ++i) (void)(*detector)->Detect(images[static_cast<size_t>(i) % images.size()]);
  LatencySummary summary;
  std::vector<double> cpu;
  for (int i = 0; i < frames; ++i) {
    const double c0 = ThreadCpuMs();
    auto frame = (*detector)->Detect(images[static_cast<size_t>(i) % images.size()]);
    cpu.push_back(ThreadCpuMs() - c0);
    if (frame.ok()) summary.Add(frame->timing);
  }
  std::sort(cpu.begin(), cpu.end());
  const StageTiming m = summary.Quantile(0.5);
  const double share = 100.0 * (m.preprocess_ms + m.postprocess_ms) / m.inference_ms;
  fmt::print("| {:<28} | {} | {:6.2f} | {:7.2f} | {:5.2f} | {:7.2f} | {:6.1f} | {:5.1f} % | {} |\n",
             card.stem().string(), threads, m.preprocess_ms, m.inference_ms, m.postprocess_ms, m.total_ms,
             1000.0 / m.total_ms, share, threads == 1 ? fmt::format("{:7.2f}", cpu[cpu.size() / 2]) : "      -");
}

}  // namespace

int main(int argc, char** argv) {
  const Args args = Parse(argc, argv);
  std::vector<cv::Mat> images;
  auto inputs = ListImageInputs(args.images);
  if (!inputs.ok()) {
    fmt::print(stderr, "detector_benchmark: {}\n", inputs.error().ToString());
    return 2;
  }
  for (const auto& input : *inputs) {
    if (auto image = ReadImage(input.path); image.ok()) images.push_back(*image);
  }
  std::vector<fs::path> cards;
  for (const auto& e : fs::directory_iterator(args.models)) {
    if (e.path().extension() == ".yaml" && (args.only.empty() || e.path().stem() == args.only)) cards.push_back(e.path());
  }
  std::sort(cards.begin(), cards.end());
  fmt::print("{} images, {} frames per row (medians)\n\n", images.size(), args.frames);
  fmt::print("| model | threads | pre ms | infer ms | post ms | total ms | FPS | (pre+post)/infer | cpu ms (1 thr) |\n");
  fmt::print("|---|---|---|---|---|---|---|---|---|\n");
  for (const fs::path& card : cards) {
    for (int threads : {1, 2}) RunOne(card, threads, images, args.frames);
  }
  return 0;
}
