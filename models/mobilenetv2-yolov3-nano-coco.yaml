# MobileNetV2-YOLOv3-Nano, COCO-80 (darknet cfg + weights): ../../shared/models/mobilenetv2-yolov3-nano-coco/SOURCE.md.
# Plain stretch to 320x320, RGB, 0..1 (blobFromImage(bgr, 1/255, 320x320, swapRB=true)).
# OpenCV's Region layer decodes the boxes; scores below 0.2 are already zeroed by it.
name: mobilenetv2-yolov3-nano-coco
layout: darknet
config: ../../shared/models/mobilenetv2-yolov3-nano-coco/MobileNetV2-YOLOv3-Nano-coco.cfg
model: ../../shared/models/mobilenetv2-yolov3-nano-coco/MobileNetV2-YOLOv3-Nano-coco.weights
class_names: ../../shared/models/mobilenetv2-yolov3-nano-coco/coco.names
input_width: 320
input_height: 320
colour_order: rgb
scale: 0.00392156862745098
resize: stretch
interpolation: linear
score_threshold: 0.3
nms_threshold: 0.45
