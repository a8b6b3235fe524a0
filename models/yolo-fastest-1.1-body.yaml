# Yolo-Fastest 1.1 body, person only (darknet cfg + weights): ../../shared/models/yolo-fastest-1.1-body/SOURCE.md.
# Plain stretch to 320x320, RGB, 0..1 (blobFromImage(bgr, 1/255, 320x320, swapRB=true)).
# OpenCV's Region layer decodes the boxes; scores below 0.2 are already zeroed by it.
name: yolo-fastest-1.1-body
layout: darknet
config: ../../shared/models/yolo-fastest-1.1-body/yolo-fastest-1.1_body.cfg
model: ../../shared/models/yolo-fastest-1.1-body/yolo-fastest-1.1_body.weights
class_names: ../../shared/models/yolo-fastest-1.1-body/body.names
input_width: 320
input_height: 320
colour_order: rgb
scale: 0.00392156862745098
resize: stretch
interpolation: linear
score_threshold: 0.3
nms_threshold: 0.45
rename: {body: person}   # its single class 'body' is a COCO person
