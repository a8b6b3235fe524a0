#include "semnav/perception/decoder_registry.h"

#include <map>

namespace semnav::perception {
namespace {

std::map<std::string, LayoutInfo, std::less<>>& Registry() {
  static std::map<std::string, LayoutInfo, std::less<>> registry = [] {
    std::map<std::string, LayoutInfo, std::less<>> r;
    auto add = [&r](LayoutInfo info) { r[info.name] = std::move(info); };
    add({"darknet", &DecodeDarknet, true, true, {}, {}, 0,
         "darknet cfg + weights (YOLOv3/v4, Yolo-Fastest, MobileNet-YOLO); OpenCV's Region layer decodes"});
    add({"yolov5", &DecodeYoloV5, true, false, {}, {}, 0, "YOLOv5 ONNX, [1, N, 5 + C] decoded rows"});
    add({"yolox", &DecodeYolox, true, false, {8, 16, 32}, {}, 0, "YOLOX ONNX, [1, N, 5 + C] raw grid rows"});
    add({"nanodet", &DecodeNanoDet, true, false, {8, 16, 32}, {}, 8,
         "NanoDet-m ONNX, per-stride class and distribution-box maps"});
    add({"fastestdet", &DecodeFastestDet, true, false, {}, {}, 0, "FastestDet ONNX, [1, 5 + C, H/16, W/16]"});
    // Anchors of dog-qiuqiu/Yolo-FastestV2 coco.data at 352x352 (shared/models/yolo-fastestv2/SOURCE.md).
    add({"yolo-fastestv2",
         &DecodeYoloFastestV2,
         true,
         false,
         {16, 32},
         {{{12.64F, 19.39F}, {37.88F, 51.48F}, {55.71F, 138.31F}},
          {{126.91F, 78.23F}, {131.57F, 214.55F}, {279.92F, 258.87F}}},
         0,
         "Yolo-FastestV2 ONNX, [cells, 5A + C], YOLOv5-style anchors"});
    add({"yolov8", &DecodeYoloV8, true, false, {}, {}, 16,
         "YOLOv8 ONNX cut before the head (raw DFL maps), or decoded [1, 4 + C, N]"});
    add({"yolov10", &DecodeYoloV10, false, false, {}, {}, 0, "YOLOv10 ONNX, NMS-free [1, N, 6]"});
    return r;
  }();
  return registry;
}

}  // namespace

const LayoutInfo* FindLayout(std::string_view name) {
  const auto& r = Registry();
  const auto it = r.find(name);
  return it == r.end() ? nullptr : &it->second;
}

std::vector<std::string> LayoutNames() {
  std::vector<std::string> names;
  for (const auto& [name, info] : Registry()) names.push_back(name);
  return names;
}

void RegisterLayout(LayoutInfo layout) { Registry()[layout.name] = std::move(layout); }

DecodeParams MakeDecodeParams(const ModelCard& card, const LayoutInfo& layout, int num_classes) {
  DecodeParams p;
  p.input_width = card.input_width;
  p.input_height = card.input_height;
  p.num_classes = num_classes;
  p.score_threshold = card.score_threshold;
  p.strides = card.strides.empty() ? layout.default_strides : card.strides;
  p.anchors = card.anchors.empty() ? layout.default_anchors : card.anchors;
  p.dfl_bins = card.dfl_bins > 0 ? card.dfl_bins : layout.default_dfl_bins;
  return p;
}

}  // namespace semnav::perception
