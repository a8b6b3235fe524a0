#pragma once

// Detections as JSON and as boxes drawn on the image.

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "semnav/perception/detector.h"

namespace semnav::perception {

// Keys in this order (ordered_json):
// {"image": ..., "detections": [{"class": "tv", "class_id": 62, "score": 0.9, "box": [x, y, w, h]}],
//  "timing_ms": {"preprocess": ..., "inference": ..., "postprocess": ..., "total": ...}}
nlohmann::ordered_json DetectionFrameToJson(const std::string& image, const DetectionFrame& frame);

// Draws each box with a filled label "class 0.87" in a colour per class, sized to the image so it
// stays readable; labels are kept inside the image.
void DrawDetections(cv::Mat& image, const std::vector<msg::Detection2D>& detections);

}  // namespace semnav::perception
