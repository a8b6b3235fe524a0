#include "semnav/perception/detector.h"

#include <fmt/format.h>

#include <fstream>
#include <opencv2/imgproc.hpp>

#include "semnav/core/coco_classes.h"

namespace semnav::perception {

Status DetectorOptions::Validate() const {
  if (num_threads < 0) return MakeError(ErrorCode::kInvalidArgument, "must be >= 0").WithField("num_threads");
  if (score_threshold && !(*score_threshold >= 0.0F && *score_threshold <= 1.0F)) {
    return MakeError(ErrorCode::kInvalidArgument, "must be in [0, 1]").WithField("score_threshold");
  }
  if (nms_threshold && !(*nms_threshold > 0.0F && *nms_threshold <= 1.0F)) {
    return MakeError(ErrorCode::kInvalidArgument, "must be in (0, 1]").WithField("nms_threshold");
  }
  return Status::Ok();
}

Result<DetectionFrame> Detector::Detect(const msg::Image& image) {
  cv::Mat bgr = image.data;
  if (image.encoding == "rgb8") {
    cv::cvtColor(image.data, bgr, cv::COLOR_RGB2BGR);
  } else if (image.encoding != "bgr8" && image.encoding != "mono8" && !image.encoding.empty()) {
    return MakeError(ErrorCode::kUnsupported, "image encoding '" + image.encoding + "' (use bgr8, rgb8 or mono8)");
  }
  Result<DetectionFrame> frame = Detect(bgr);
  if (frame.ok()) {
    for (auto& d : frame->detections) d.header = image.header;
  }
  return frame;
}

Result<std::vector<std::string>> ReadClassNames(const std::filesystem::path& path,
                                                const std::map<std::string, std::string>& rename) {
  std::ifstream in(path);
  if (!in) return MakeError(ErrorCode::kNotFound, "class-name file not found").WithFile(path.string());
  std::vector<std::string> names;
  int blank_line = 0;
  int number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    std::string name = CanonicalClassName(line);
    if (name.empty()) {
      if (blank_line == 0) blank_line = number;
      continue;
    }
    if (blank_line != 0) {
      return MakeError(ErrorCode::kParseError, "empty class name between names").WithFile(path.string())
          .WithLine(blank_line);
    }
    // The card's rename map may use the file's spelling ("tvmonitor") or the official one ("tv").
    auto it = rename.begin();
    while (it != rename.end() && CanonicalClassName(it->first) != name) ++it;
    if (it != rename.end()) name = CanonicalClassName(it->second);
    names.push_back(std::move(name));
  }
  if (names.empty()) return MakeError(ErrorCode::kParseError, "no class names").WithFile(path.string());
  return names;
}

}  // namespace semnav::perception
