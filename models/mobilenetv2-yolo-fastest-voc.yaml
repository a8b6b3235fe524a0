# MobileNetV2-YOLO-Fastest v2, Pascal VOC-20 (names mapped to COCO: sofa -> couch, tvmonitor -> tv ...) (darknet cfg + weights): ../../shared/models/mobilenetv2-yolo-fastest-voc/SOURCE.md.
# Plain stretch to 320x320, RGB, 0..1 (blobFromImage(bgr, 1/255, 320x320, swapRB=true)).
# OpenCV's Region layer decodes the boxes; scores below 0.2 are already zeroed by it.
name: mobilenetv2-yolo-fastest-voc
layout: darknet
config: ../../shared/models/mobilenetv2-yolo-fastest-voc/MobileNetV2-YOLO-Fastest-voc-v2.cfg
model: ../../shared/models/mobilenetv2-yolo-fastest-voc/MobileNetV2-YOLO-Fastest-voc-v2.weights
class_names: ../../shared/models/mobilenetv2-yolo-fastest-voc/voc.names
input_width: 320
input_height: 320
colour_order: rgb
scale: 0.00392156862745098
resize: stretch
interpolation: linear
score_threshold: 0.3
nms_threshold: 0.45
