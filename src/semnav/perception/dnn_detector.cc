// The OpenCV DNN backend of Detector: one class for darknet and ONNX models; the layout's decoder
// (decoder_registry.h) does the model-specific part.

#include <fmt/format.h>

#include <chrono>
#include <opencv2/core/utility.hpp>
#include <opencv2/dnn.hpp>
#include <set>

#include "semnav/core/atomic_file.h"
#include "semnav/core/coco_classes.h"
#include "semnav/perception/decoder_registry.h"
#include "semnav/perception/detector.h"
#include "semnav/perception/internal/darknet_check.h"
#include "semnav/perception/internal/load_errors.h"
#include "semnav/perception/nms.h"
#include "semnav/perception/preprocess.h"

namespace semnav::perception {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double Ms(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double, std::milli>(b - a).count(); }

Status RequireFile(const fs::path& path, const fs::path& card, const char* field) {
  if (path.empty()) {
    return MakeError(ErrorCode::kInvalidArgument, "missing (this layout needs it)")
        .WithFile(card.string())
        .WithField(field);
  }
  if (!fs::is_regular_file(path)) return MakeError(ErrorCode::kNotFound, "file not found").WithFile(path.string());
  return Status::Ok();
}

Result<cv::dnn::Net> ReadNet(const ModelCard& card, const LayoutInfo& layout) {
  try {
    cv::dnn::Net net = layout.darknet ? cv::dnn::readNetFromDarknet(card.config.string(), card.model.string())
                                      : cv::dnn::readNet(card.model.string());
    if (net.empty()) throw cv::Exception(0, "empty network", "readNet", __FILE__, __LINE__);
    net.setPreferableBackend(cv::dnn::DNN_BACKEND_OPENCV);
    net.setPreferableTarget(cv::dnn::DNN_TARGET_CPU);
    return net;
  } catch (const cv::Exception& e) {
    internal::OnnxOperators ops;
    if (!layout.darknet) {
      if (Result<std::string> bytes = ReadFile(card.model); bytes.ok()) ops = internal::ScanOnnxOperators(*bytes);
    }
    return internal::ExplainLoadFailure(card.layout, ops, e.what(), card.model);
  }
}

class DnnDetector final : public Detector {
 public:
  DnnDetector(ModelCard card, const LayoutInfo& layout, std::vector<std::string> names, cv::dnn::Net net)
      : card_(std::move(card)),
        layout_(layout),
        names_(std::move(names)),
        net_(std::move(net)),
        preprocessor_(PreprocessOptions::FromCard(card_)),
        params_(MakeDecodeParams(card_, layout_, static_cast<int>(names_.size()))) {
    output_names_ = net_.getUnconnectedOutLayersNames();
    for (size_t i = 0; i < names_.size(); ++i) {
      class_ids_.push_back(CocoClassId(names_[i]).value_or(static_cast<int>(i)));
    }
    keep_.assign(names_.size(), true);
  }

  Status Configure(const DetectorOptions& options);
  Status WarmUp();

  Result<DetectionFrame> Detect(const cv::Mat& bgr) override;
  const ModelCard& card() const override { return card_; }
  const std::vector<std::string>& class_names() const override { return names_; }

 private:
  ModelCard card_;
  const LayoutInfo& layout_;
  std::vector<std::string> names_;
  std::vector<int> class_ids_;
  std::vector<bool> keep_;  // allow-list per class index
  cv::dnn::Net net_;
  std::vector<std::string> output_names_;
  Preprocessor preprocessor_;
  DecodeParams params_;
  NmsOptions nms_;
  Tensors outputs_;
};

Status DnnDetector::Configure(const DetectorOptions& options) {
  if (options.score_threshold) params_.score_threshold = *options.score_threshold;
  nms_.iou_threshold = options.nms_threshold.value_or(card_.nms_threshold);
  nms_.class_agnostic = card_.class_agnostic_nms;
  if (!options.allowed_classes.empty()) {
    keep_.assign(names_.size(), false);
    for (const std::string& wanted : options.allowed_classes) {
      const std::string name = CanonicalClassName(wanted);
      bool found = false;
      for (size_t i = 0; i < names_.size(); ++i) {
        if (names_[i] == name) keep_[i] = found = true;
      }
      if (!found) {
        return MakeError(ErrorCode::kInvalidArgument,
                         fmt::format("class '{}' is not one of the model's {} classes", wanted, names_.size()))
            .WithFile(card_.class_names.string());
      }
    }
  }
  return Status::Ok();
}

// One forward pass on a blank input: checks that the input size fits the model and that the outputs
// have the layout's shapes and the names file's class count, and takes the first-call cost here.
Status DnnDetector::WarmUp() {
  const cv::Mat blank(card_.input_height, card_.input_width, CV_8UC3, cv::Scalar::all(card_.pad_value));
  const cv::Mat& blob = preprocessor_.Run(blank, nullptr);
  try {
    net_.setInput(blob);
    net_.forward(outputs_, output_names_);
  } catch (const cv::Exception& e) {
    return MakeError(ErrorCode::kUnsupported,
                     fmt::format("the model does not run on a {}x{} input (check input_width / input_height): {}",
                                 card_.input_width, card_.input_height, e.err))
        .WithFile(card_.card_path.empty() ? card_.model.string() : card_.card_path.string());
  }
  DecodeParams check = params_;
  check.score_threshold = 2.0F;  // shapes only: keep nothing
  auto decoded = layout_.decode(outputs_, check);
  if (!decoded.ok()) {
    Error e = decoded.error();
    if (e.field == "class_names") {
      e.field.clear();
      return std::move(e).WithFile(card_.class_names.string());
    }
    return std::move(e).WithFile(card_.model.string());
  }
  return Status::Ok();
}

Result<DetectionFrame> DnnDetector::Detect(const cv::Mat& bgr) {
  if (bgr.empty() || bgr.depth() != CV_8U || (bgr.channels() != 1 && bgr.channels() != 3 && bgr.channels() != 4)) {
    return MakeError(ErrorCode::kInvalidArgument, "detector input must be a non-empty 8-bit grey, BGR or BGRA image");
  }
  DetectionFrame frame;
  const auto t0 = Clock::now();
  InputTransform transform;
  const cv::Mat& blob = preprocessor_.Run(bgr, &transform);
  const auto t1 = Clock::now();
  try {
    net_.setInput(blob);
    net_.forward(outputs_, output_names_);
  } catch (const cv::Exception& e) {
    return MakeError(ErrorCode::kUnsupported, "inference failed: " + e.err).WithFile(card_.model.string());
  }
  const auto t2 = Clock::now();
  auto candidates = layout_.decode(outputs_, params_);
  if (!candidates.ok()) return candidates.error();
  std::vector<int> kept;
  if (layout_.needs_nms) {
    kept = NonMaximumSuppression(*candidates, nms_);
  } else {
    kept.resize(candidates->size());
    for (size_t i = 0; i < kept.size(); ++i) kept[i] = static_cast<int>(i);
    std::stable_sort(kept.begin(), kept.end(), [&](int a, int b) {
      return (*candidates)[static_cast<size_t>(a)].score > (*candidates)[static_cast<size_t>(b)].score;
    });
  }
  for (int k : kept) {
    const Candidate& c = (*candidates)[static_cast<size_t>(k)];
    if (!keep_[static_cast<size_t>(c.class_index)]) continue;
    const cv::Rect2f box = transform.ToImage(c.box);
    msg::Detection2D d;
    d.bbox = msg::BoundingBox2D::FromXywh(box.x, box.y, box.width, box.height);
    d.class_id = class_ids_[static_cast<size_t>(c.class_index)];
    d.class_name = names_[static_cast<size_t>(c.class_index)];
    d.score = c.score;
    frame.detections.push_back(std::move(d));
  }
  const auto t3 = Clock::now();
  frame.timing = {Ms(t0, t1), Ms(t1, t2), Ms(t2, t3), Ms(t0, t3)};
  return frame;
}

}  // namespace

Result<std::unique_ptr<Detector>> CreateDetector(const ModelCard& card, const DetectorOptions& options) {
  if (Status s = options.Validate(); !s.ok()) return s.error();
  if (Status s = card.Validate(); !s.ok()) return s.error();
  const LayoutInfo* layout = FindLayout(card.layout);
  if (layout == nullptr) {
    return MakeError(ErrorCode::kInvalidArgument,
                     fmt::format("unknown layout '{}' (known: {})", card.layout, fmt::join(LayoutNames(), ", ")))
        .WithFile(card.card_path.string()).WithField("layout");
  }
  if (Status s = RequireFile(card.model, card.card_path, "model"); !s.ok()) return s.error();
  if (layout->darknet) {
    if (Status s = RequireFile(card.config, card.card_path, "config"); !s.ok()) return s.error();
    if (Status s = internal::CheckDarknetWeights(card.config, card.model); !s.ok()) return s.error();
  }
  if (Status s = RequireFile(card.class_names, card.card_path, "class_names"); !s.ok()) return s.error();
  auto names = ReadClassNames(card.class_names, card.rename);
  if (!names.ok()) return names.error();
  if (options.num_threads > 0) cv::setNumThreads(options.num_threads);
  auto net = ReadNet(card, *layout);
  if (!net.ok()) return net.error();
  auto detector = std::make_unique<DnnDetector>(card, *layout, std::move(names).value(), std::move(net).value());
  if (Status s = detector->Configure(options); !s.ok()) return s.error();
  if (Status s = detector->WarmUp(); !s.ok()) return s.error();
  return std::unique_ptr<Detector>(std::move(detector));
}

Result<std::unique_ptr<Detector>> LoadDetector(const std::filesystem::path& card_path, const DetectorOptions& options) {
  auto card = LoadModelCard(card_path);
  if (!card.ok()) return card.error();
  return CreateDetector(*card, options);
}

}  // namespace semnav::perception
