#pragma once

// The 80 COCO class names in the contiguous order YOLO models use (0 = person ... 79 = toothbrush),
// with the official spelling ("tv", "couch", "dining table", "potted plant").

#include <array>
#include <string_view>

namespace semnav::sim::internal {

inline constexpr std::array<std::string_view, 80> kCocoNames = {
    "person", "bicycle", "car", "motorcycle", "airplane", "bus", "train", "truck", "boat",
    "traffic light", "fire hydrant", "stop sign", "parking meter", "bench", "bird", "cat", "dog",
    "horse", "sheep", "cow", "elephant", "bear", "zebra", "giraffe", "backpack", "umbrella",
    "handbag", "tie", "suitcase", "frisbee", "skis", "snowboard", "sports ball", "kite",
    "baseball bat", "baseball glove", "skateboard", "surfboard", "tennis racket", "bottle",
    "wine glass", "cup", "fork", "knife", "spoon", "bowl", "banana", "apple", "sandwich", "orange",
    "broccoli", "carrot", "hot dog", "pizza", "donut", "cake", "chair", "couch", "potted plant",
    "bed", "dining table", "toilet", "tv", "laptop", "mouse", "remote", "keyboard", "cell phone",
    "microwave", "oven", "toaster", "sink", "refrigerator", "book", "clock", "vase", "scissors",
    "teddy bear", "hair drier", "toothbrush"};

// Index of a COCO name, or -1.
inline int CocoClassId(std::string_view name) {
  for (std::size_t i = 0; i < kCocoNames.size(); ++i) {
    if (kCocoNames[i] == name) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace semnav::sim::internal
