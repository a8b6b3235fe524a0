# NanoDet-m 416 int8 (QOperator: QLinearConv ...), COCO-80, ONNX: ../../shared/models/nanodet-m-416-int8/SOURCE.md.
# Keep the aspect ratio (INTER_AREA), centre on a black canvas, BGR, (pixel - mean) / std.
name: nanodet-m-416-int8
layout: nanodet
model: ../../shared/models/nanodet-m-416-int8/nanodet-m-416-int8.onnx
class_names: ../../shared/models/nanodet-m-416-int8/coco.names
input_width: 416
input_height: 416
colour_order: bgr
scale: 1.0
mean: [103.53, 116.28, 123.675]
std: [57.375, 57.12, 58.395]
resize: letterbox_centre
interpolation: area
pad_value: 0
score_threshold: 0.3
nms_threshold: 0.45
strides: [8, 16, 32]
dfl_bins: 8
