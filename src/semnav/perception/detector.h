#pragma once

// The 2D object detector interface: an image in, Detection2D boxes (original-image pixels, COCO id,
// official COCO name, score) out, with the time each stage took (seed 002, table 2: pre-processing,
// inference, post-processing). LoadDetector builds one from a model card; the layout named in the
// card picks the decoder (decoder_registry.h).

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "semnav/core/error.h"
#include "semnav/messages/image.h"
#include "semnav/perception/model_card.h"

namespace semnav::perception {

// Milliseconds per stage of one frame. total = preprocess + inference + postprocess.
struct StageTiming {
  double preprocess_ms = 0.0;   // resize, letterbox, normalise into the input blob
  double inference_ms = 0.0;    // net.setInput + net.forward
  double postprocess_ms = 0.0;  // decode, threshold, NMS, map boxes back, class filter
  double total_ms = 0.0;
};

struct DetectionFrame {
  std::vector<msg::Detection2D> detections;  // best score first
  StageTiming timing;
};

struct DetectorOptions {
  // cv::setNumThreads(num_threads) at load time; 0 keeps OpenCV's default (all cores). OpenCV's
  // thread pool is process-wide, so the last detector loaded decides.
  int num_threads = 0;
  std::optional<float> score_threshold;  // overrides the card's score_threshold
  std::optional<float> nms_threshold;    // overrides the card's nms_threshold
  // Keep only these classes (any spelling: "tv" or "tvmonitor"); empty keeps all. A name the model
  // does not have is an error at load time.
  std::vector<std::string> allowed_classes;

  Status Validate() const;
};

class Detector {
 public:
  virtual ~Detector() = default;
  // `bgr`: an 8-bit BGR (or grey / BGRA) image. Detections carry an empty header.
  virtual Result<DetectionFrame> Detect(const cv::Mat& bgr) = 0;
  // The card the detector was built from (paths resolved).
  virtual const ModelCard& card() const = 0;
  // Official class name per model output index.
  virtual const std::vector<std::string>& class_names() const = 0;

  // An Image message ("bgr8", "rgb8", "mono8"): detections get the image's header.
  Result<DetectionFrame> Detect(const msg::Image& image);
};

// Reads the card and builds its detector. Every expected failure (missing or mismatched files, a
// class-name file with the wrong count, a model OpenCV 4.6 cannot load, an unknown layout) is an
// Error naming the file.
Result<std::unique_ptr<Detector>> LoadDetector(const std::filesystem::path& card_path,
                                               const DetectorOptions& options = {});
Result<std::unique_ptr<Detector>> CreateDetector(const ModelCard& card, const DetectorOptions& options = {});

// Reads a names file (one per line) and returns the official COCO spelling of each, after the
// card's `rename` map. Errors: missing file, no names, an empty line between names.
Result<std::vector<std::string>> ReadClassNames(const std::filesystem::path& path,
                                                const std::map<std::string, std::string>& rename = {});

}  // namespace semnav::perception
