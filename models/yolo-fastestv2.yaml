# Yolo-FastestV2, COCO-80, ONNX (hpc203 conversion; no licence stated upstream): ../../shared/models/yolo-fastestv2/SOURCE.md.
# Plain stretch to 352x352 (blobFromImage), BGR, 0..1; YOLOv5-style anchors, strides 16 then 32.
name: yolo-fastestv2
layout: yolo-fastestv2
model: ../../shared/models/yolo-fastestv2/yolo-fastestv2.onnx
class_names: ../../shared/models/yolo-fastestv2/coco.names
input_width: 352
input_height: 352
colour_order: bgr
scale: 0.00392156862745098
resize: stretch
interpolation: linear
score_threshold: 0.3
nms_threshold: 0.45
strides: [16, 32]
anchors:
  - [[12.64, 19.39], [37.88, 51.48], [55.71, 138.31]]
  - [[126.91, 78.23], [131.57, 214.55], [279.92, 258.87]]
