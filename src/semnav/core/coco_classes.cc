#include "semnav/core/coco_classes.h"

#include <array>
#include <utility>

namespace semnav {
namespace {

constexpr std::array<std::string_view, 80> kCocoNames = {
    "person",        "bicycle",      "car",           "motorcycle",    "airplane",     "bus",
    "train",         "truck",        "boat",          "traffic light", "fire hydrant", "stop sign",
    "parking meter", "bench",        "bird",          "cat",           "dog",          "horse",
    "sheep",         "cow",          "elephant",      "bear",          "zebra",        "giraffe",
    "backpack",      "umbrella",     "handbag",       "tie",           "suitcase",     "frisbee",
    "skis",          "snowboard",    "sports ball",   "kite",          "baseball bat", "baseball glove",
    "skateboard",    "surfboard",    "tennis racket", "bottle",        "wine glass",   "cup",
    "fork",          "knife",        "spoon",         "bowl",          "banana",       "apple",
    "sandwich",      "orange",       "broccoli",      "carrot",        "hot dog",      "pizza",
    "donut",         "cake",         "chair",         "couch",         "potted plant", "bed",
    "dining table",  "toilet",       "tv",            "laptop",        "mouse",        "remote",
    "keyboard",      "cell phone",   "microwave",     "oven",          "toaster",      "sink",
    "refrigerator",  "book",         "clock",         "vase",          "scissors",     "teddy bear",
    "hair drier",    "toothbrush"};

// darknet coco.names / voc.names spellings -> official COCO names.
constexpr std::array<std::pair<std::string_view, std::string_view>, 6> kAliases = {{
    {"sofa", "couch"},
    {"tvmonitor", "tv"},
    {"diningtable", "dining table"},
    {"pottedplant", "potted plant"},
    {"motorbike", "motorcycle"},
    {"aeroplane", "airplane"},
}};

std::string_view Trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

}  // namespace

std::span<const std::string_view> CocoClassNames() { return kCocoNames; }

std::string CanonicalClassName(std::string_view name) {
  name = Trim(name);
  for (const auto& [old_name, official] : kAliases) {
    if (name == old_name) return std::string(official);
  }
  return std::string(name);
}

std::optional<int> OfficialCocoClassId(std::string_view name) {
  for (size_t i = 0; i < kCocoNames.size(); ++i) {
    if (kCocoNames[i] == name) return static_cast<int>(i);
  }
  return std::nullopt;
}

std::optional<int> CocoClassId(std::string_view name) { return OfficialCocoClassId(CanonicalClassName(name)); }

}  // namespace semnav
