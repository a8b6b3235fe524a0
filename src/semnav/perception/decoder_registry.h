#pragma once

// The output layouts semnav can decode, registered by name (the `layout:` of a model card).
// A layout bundles its decoder, whether NMS must follow, and its default parameters.

#include <string>
#include <string_view>
#include <vector>

#include "semnav/perception/decoders.h"
#include "semnav/perception/model_card.h"

namespace semnav::perception {

using DecodeFunction = Result<std::vector<Candidate>> (*)(const Tensors&, const DecodeParams&);

struct LayoutInfo {
  std::string name;
  DecodeFunction decode = nullptr;
  bool needs_nms = true;          // false for NMS-free heads (YOLOv10)
  bool darknet = false;           // loaded from cfg + weights instead of ONNX
  std::vector<int> default_strides;
  std::vector<std::vector<std::array<float, 2>>> default_anchors;
  int default_dfl_bins = 0;
  std::string description;
};

// nullptr for an unknown name.
const LayoutInfo* FindLayout(std::string_view name);
std::vector<std::string> LayoutNames();

// Adds (or replaces) a layout: for users' own decoders. Not thread-safe; call at start-up.
void RegisterLayout(LayoutInfo layout);

// DecodeParams for `card`: the card's values, or the layout's defaults where the card leaves them.
DecodeParams MakeDecodeParams(const ModelCard& card, const LayoutInfo& layout, int num_classes);

}  // namespace semnav::perception
