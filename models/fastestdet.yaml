# FastestDet, COCO-80, ONNX: ../../shared/models/fastestdet/SOURCE.md.
# Plain resize to 352x352 with INTER_AREA (the reference demo), BGR, 0..1.
# Upstream's demo uses conf 0.65 with class-agnostic NMS; 0.3 + per-class NMS matches the reference
# detections in ../../shared/models/reference_detections_opencv46.json.
name: fastestdet
layout: fastestdet
model: ../../shared/models/fastestdet/FastestDet.onnx
class_names: ../../shared/models/fastestdet/coco.names
input_width: 352
input_height: 352
colour_order: bgr
scale: 0.00392156862745098
resize: stretch
interpolation: area
score_threshold: 0.3
nms_threshold: 0.45
