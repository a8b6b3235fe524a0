#include "semnav/perception/preprocess.h"

#include <opencv2/imgproc.hpp>

#include "semnav/core/error.h"
#include "semnav/perception/internal/area_resize.h"

namespace semnav::perception {

PreprocessOptions PreprocessOptions::FromCard(const ModelCard& card) {
  PreprocessOptions o;
  o.width = card.input_width;
  o.height = card.input_height;
  o.swap_rb = card.colour_order == ColourOrder::kRgb;
  o.scale = card.scale;
  o.mean = card.mean;
  o.std = card.std;
  o.resize = card.resize;
  o.interpolation = card.interpolation;
  o.pad_value = card.pad_value;
  return o;
}

cv::Rect2f InputTransform::ToImage(const cv::Rect2f& b) const {
  return {static_cast<float>((b.x - offset_x) / scale_x), static_cast<float>((b.y - offset_y) / scale_y),
          static_cast<float>(b.width / scale_x), static_cast<float>(b.height / scale_y)};
}

ResizePlan PlanResize(const PreprocessOptions& o, int w, int h) {
  if (o.resize == ResizeMode::kStretch || w * o.height == h * o.width) return {o.width, o.height, 0, 0};
  ResizePlan plan;
  // The limiting side gets exactly the input size; the other is truncated as the Python demos do
  // (int(w * r)), so boxes line up with the reference detections.
  if (static_cast<double>(o.width) / w < static_cast<double>(o.height) / h) {
    plan.width = o.width;
    plan.height = static_cast<int>(static_cast<double>(h) * o.width / w);
  } else {
    plan.height = o.height;
    plan.width = static_cast<int>(static_cast<double>(w) * o.height / h);
  }
  plan.width = std::max(plan.width, 1);
  plan.height = std::max(plan.height, 1);
  if (o.resize == ResizeMode::kLetterboxCentre) {
    plan.left = (o.width - plan.width) / 2;
    plan.top = (o.height - plan.height) / 2;
  }
  return plan;
}

Preprocessor::Preprocessor(PreprocessOptions options) : options_(options) {
  SEMNAV_CHECK(options_.width > 0 && options_.height > 0, "preprocessor input size must be > 0");
  blob_.create(std::vector<int>{1, 3, options_.height, options_.width}, CV_32F);
}

const cv::Mat& Preprocessor::Run(const cv::Mat& image, InputTransform* transform) {
  SEMNAV_CHECK(!image.empty() && image.depth() == CV_8U, "preprocessor needs a non-empty 8-bit image");
  const cv::Mat* src = &image;
  if (image.channels() == 1) {
    cv::cvtColor(image, converted_, cv::COLOR_GRAY2BGR);
    src = &converted_;
  } else if (image.channels() == 4) {
    cv::cvtColor(image, converted_, cv::COLOR_BGRA2BGR);
    src = &converted_;
  }
  const PreprocessOptions& o = options_;
  const ResizePlan plan = PlanResize(o, src->cols, src->rows);
  const cv::Mat* resized = src;
  if (src->cols != plan.width || src->rows != plan.height) {
    if (o.interpolation == Interpolation::kArea) {
      internal::ResizeArea(*src, resized_, cv::Size(plan.width, plan.height));
    } else {
      cv::resize(*src, resized_, cv::Size(plan.width, plan.height), 0.0, 0.0, cv::INTER_LINEAR);
    }
    resized = &resized_;
  }
  cv::split(*resized, planes_);
  const bool padded = plan.width != o.width || plan.height != o.height;
  const cv::Rect roi(plan.left, plan.top, plan.width, plan.height);
  for (int c = 0; c < 3; ++c) {
    cv::Mat plane(o.height, o.width, CV_32F, blob_.ptr<float>() + static_cast<size_t>(c) * o.width * o.height);
    const double alpha = o.scale / o.std[static_cast<size_t>(c)];
    const double beta = -o.mean[static_cast<size_t>(c)] * alpha;
    if (padded) plane.setTo(o.pad_value * alpha + beta);
    cv::Mat target = plane(roi);
    planes_[static_cast<size_t>(o.swap_rb ? 2 - c : c)].convertTo(target, CV_32F, alpha, beta);
  }
  if (transform != nullptr) {
    transform->scale_x = static_cast<double>(plan.width) / src->cols;
    transform->scale_y = static_cast<double>(plan.height) / src->rows;
    transform->offset_x = plan.left;
    transform->offset_y = plan.top;
  }
  return blob_;
}

}  // namespace semnav::perception
