#include "semnav/perception/detection_io.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace semnav::perception {

nlohmann::ordered_json DetectionFrameToJson(const std::string& image, const DetectionFrame& frame) {
  // Divide (not multiply) by the inverse unit so the JSON shows 63.37, not 63.370000000000005.
  auto round = [](double v, double unit) { return std::round(v / unit) / std::round(1.0 / unit); };
  nlohmann::ordered_json detections = nlohmann::ordered_json::array();
  for (const msg::Detection2D& d : frame.detections) {
    detections.push_back({{"class", d.class_name},
                          {"class_id", d.class_id},
                          {"score", round(d.score, 1e-4)},
                          {"box", {round(d.bbox.min_x(), 0.01), round(d.bbox.min_y(), 0.01), round(d.bbox.size_x, 0.01),
                                   round(d.bbox.size_y, 0.01)}}});
  }
  const StageTiming& t = frame.timing;
  return {{"image", image},
          {"detections", std::move(detections)},
          {"timing_ms",
           {{"preprocess", round(t.preprocess_ms, 1e-3)},
            {"inference", round(t.inference_ms, 1e-3)},
            {"postprocess", round(t.postprocess_ms, 1e-3)},
            {"total", round(t.total_ms, 1e-3)}}}};
}

namespace {

cv::Scalar ClassColour(int class_id) {
  // Evenly spread hues (golden-angle steps) so neighbouring ids differ; full saturation, bright.
  const int hue = static_cast<int>(std::fmod(std::abs(class_id) * 137.508, 180.0));
  cv::Mat hsv(1, 1, CV_8UC3, cv::Scalar(hue, 220, 255));
  cv::Mat bgr;
  cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
  const auto p = bgr.at<cv::Vec3b>(0, 0);
  return {static_cast<double>(p[0]), static_cast<double>(p[1]), static_cast<double>(p[2])};
}

}  // namespace

void DrawDetections(cv::Mat& image, const std::vector<msg::Detection2D>& detections) {
  const double size = std::min(image.cols, image.rows);
  const double font_scale = std::max(0.45, size / 900.0);
  const int thickness = std::max(2, static_cast<int>(std::lround(size / 300.0)));
  const int font = cv::FONT_HERSHEY_SIMPLEX;
  // Draw weakest first so the strongest boxes and labels end up on top.
  for (auto it = detections.rbegin(); it != detections.rend(); ++it) {
    const msg::Detection2D& d = *it;
    const cv::Scalar colour = ClassColour(d.class_id);
    const cv::Rect box(
        cv::Point(static_cast<int>(std::lround(d.bbox.min_x())), static_cast<int>(std::lround(d.bbox.min_y()))),
        cv::Point(static_cast<int>(std::lround(d.bbox.max_x())), static_cast<int>(std::lround(d.bbox.max_y()))));
    cv::rectangle(image, box, colour, thickness, cv::LINE_AA);
    const std::string label = fmt::format("{} {:.2f}", d.class_name, d.score);
    int baseline = 0;
    const cv::Size text = cv::getTextSize(label, font, font_scale, 1, &baseline);
    const int pad = 3;
    int x = std::clamp(box.x, 0, std::max(0, image.cols - text.width - 2 * pad));
    int y = box.y - text.height - baseline - 2 * pad;  // above the box ...
    if (y < 0) y = std::clamp(box.y, 0, std::max(0, image.rows - text.height - baseline - 2 * pad));  // ... or inside
    const cv::Rect back(x, y, text.width + 2 * pad, text.height + baseline + 2 * pad);
    cv::rectangle(image, back, colour, cv::FILLED);
    const double luminance = 0.114 * colour[0] + 0.587 * colour[1] + 0.299 * colour[2];
    const cv::Scalar ink = luminance > 140 ? cv::Scalar(0, 0, 0) : cv::Scalar(255, 255, 255);
    cv::putText(image, label, cv::Point(x + pad, y + pad + text.height), font, font_scale, ink, 1, cv::LINE_AA);
  }
}

}  // namespace semnav::perception
