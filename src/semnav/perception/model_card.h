#pragma once

// A model card: everything needed to run one detector file correctly (files, output layout, the
// exact pre-processing, class names, thresholds). Cards are small YAML files (models/*.yaml); this
// header is the plain struct, model_card.cc the only place that reads YAML.
//
//   name: yolox-nano                      # free text, shown in summaries
//   layout: yolox                         # a registered layout (decoder_registry.h)
//   model: ../../shared/models/yolox-nano/yolox_nano.onnx   # .onnx, or darknet .weights
//   config: ...cfg                        # darknet only
//   class_names: .../coco_classes.txt     # one name per line, in output order
//   input_width: 416
//   input_height: 416
//   colour_order: bgr                     # channel order the network wants: bgr | rgb
//   scale: 1.0                            # value = (pixel - mean) * scale / std, pixel in 0..255
//   mean: [0, 0, 0]                       # per network input channel (after any swap)
//   std: [1, 1, 1]
//   resize: letterbox_top_left            # stretch | letterbox_top_left | letterbox_centre
//   interpolation: linear                 # linear | area
//   pad_value: 114                        # letterbox canvas value (0..255, before normalising)
//   score_threshold: 0.3
//   nms_threshold: 0.45                   # IoU; per-class NMS unless class_agnostic_nms: true
//   class_agnostic_nms: false
//   rename: {body: person}                # extra renames after the built-in COCO spellings
//   strides: [8, 16, 32]                  # layout parameters; defaults per layout
//   anchors: [[[12.64, 19.39], ...], ...] # per stride: (w, h) pairs in input pixels
//   dfl_bins: 8                           # distribution bins per box side (NanoDet 8, YOLOv8 16)
//
// Relative file paths are resolved against the folder of the card.

#include <array>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "semnav/core/error.h"

namespace semnav::perception {

enum class ColourOrder { kBgr, kRgb };
enum class ResizeMode { kStretch, kLetterboxTopLeft, kLetterboxCentre };
enum class Interpolation { kLinear, kArea };

struct ModelCard {
  std::filesystem::path card_path;    // where the card was read from (empty if built in code)
  std::string name;
  std::string layout;                 // key into the layout registry
  std::filesystem::path model;        // network weights: .onnx, or darknet .weights
  std::filesystem::path config;       // darknet .cfg; empty for ONNX
  std::filesystem::path class_names;  // names file, one per line
  int input_width = 0;
  int input_height = 0;
  ColourOrder colour_order = ColourOrder::kBgr;
  double scale = 1.0;
  std::array<double, 3> mean{0.0, 0.0, 0.0};
  std::array<double, 3> std{1.0, 1.0, 1.0};
  ResizeMode resize = ResizeMode::kStretch;
  Interpolation interpolation = Interpolation::kLinear;
  double pad_value = 0.0;
  float score_threshold = 0.3F;
  float nms_threshold = 0.45F;
  bool class_agnostic_nms = false;
  std::map<std::string, std::string> rename;
  // Layout parameters: empty / 0 means "the layout's default" (see decoder_registry.cc).
  std::vector<int> strides;
  std::vector<std::vector<std::array<float, 2>>> anchors;
  int dfl_bins = 0;

  // Range checks that do not need the files (sizes > 0, thresholds in [0, 1], std != 0 ...).
  Status Validate() const;
};

// Reads and validates a card. Errors name the card file, the line and the key; an unknown key is an
// error. The layout name is checked against the registry; the files are not opened here.
Result<ModelCard> LoadModelCard(const std::filesystem::path& card_path);

const char* ResizeModeName(ResizeMode mode);

}  // namespace semnav::perception
