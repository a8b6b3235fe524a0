# YOLOX-Nano 416, COCO-80, ONNX (official export, decode_in_inference off): ../../shared/models/yolox-nano/SOURCE.md.
# Letterbox at the top-left on a 114 canvas (INTER_LINEAR), BGR, raw 0..255.
name: yolox-nano
layout: yolox
model: ../../shared/models/yolox-nano/yolox_nano.onnx
class_names: ../../shared/models/yolox-nano/coco_classes.txt
input_width: 416
input_height: 416
colour_order: bgr
scale: 1.0
resize: letterbox_top_left
interpolation: linear
pad_value: 114
score_threshold: 0.3
nms_threshold: 0.45
strides: [8, 16, 32]
