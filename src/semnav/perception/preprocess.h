#pragma once

// Turns a BGR image into the network's input blob exactly as a model card says (stretch or
// letterbox, interpolation, channel order, (pixel - mean) * scale / std), in one pass per channel:
// resize the 8-bit image, split it, and convert each plane straight into the NCHW float blob.
// Faster than blobFromImage + extra arithmetic, and it handles per-channel std, which
// blobFromImage cannot.

#include <array>
#include <opencv2/core.hpp>
#include <vector>

#include "semnav/perception/model_card.h"

namespace semnav::perception {

struct PreprocessOptions {
  int width = 0;                 // network input size
  int height = 0;
  bool swap_rb = false;          // true: the network wants RGB (input images are BGR)
  double scale = 1.0;            // value = (pixel - mean[c]) * scale / std[c]
  std::array<double, 3> mean{0.0, 0.0, 0.0};  // per network channel
  std::array<double, 3> std{1.0, 1.0, 1.0};
  ResizeMode resize = ResizeMode::kStretch;
  Interpolation interpolation = Interpolation::kLinear;
  double pad_value = 0.0;        // letterbox canvas, in pixel units (0..255)

  static PreprocessOptions FromCard(const ModelCard& card);
};

// Maps network-input pixels back to the original image: x_image = (x_input - offset_x) / scale_x.
struct InputTransform {
  double scale_x = 1.0;
  double scale_y = 1.0;
  double offset_x = 0.0;
  double offset_y = 0.0;
  cv::Rect2f ToImage(const cv::Rect2f& input_box) const;
};

// The resized image's size and place on the input canvas (a pure function, for tests).
struct ResizePlan {
  int width = 0;
  int height = 0;
  int left = 0;
  int top = 0;
};
ResizePlan PlanResize(const PreprocessOptions& options, int image_width, int image_height);

class Preprocessor {
 public:
  explicit Preprocessor(PreprocessOptions options);
  // `image`: 8-bit BGR (grey and BGRA are converted). Returns the [1, 3, H, W] CV_32F blob; it stays
  // valid (and is reused) until the next call.
  const cv::Mat& Run(const cv::Mat& image, InputTransform* transform);
  const PreprocessOptions& options() const { return options_; }

 private:
  PreprocessOptions options_;
  cv::Mat converted_;
  cv::Mat resized_;
  std::vector<cv::Mat> planes_;
  cv::Mat blob_;
};

}  // namespace semnav::perception
