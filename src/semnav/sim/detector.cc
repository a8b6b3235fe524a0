#include "semnav/sim/detector.h"

#include <algorithm>
#include <cmath>

#include "semnav/core/coco_classes.h"

namespace semnav::sim {

const char* DetectionSourceName(DetectionSource source) {
  switch (source) {
    case DetectionSource::kTrue: return "true";
    case DetectionSource::kConfused: return "confused";
    case DetectionSource::kContactError: return "contact_error";
    case DetectionSource::kBackground: return "background";
    case DetectionSource::kMotionBlur: return "motion_blur";
    case DetectionSource::kDoorPlate: return "door_plate";
    case DetectionSource::kMisreadPlate: return "misread_plate";
  }
  return "unknown";
}

Status SimulatedDetectorOptions::Validate() const {
  auto probability = [](double p) { return p >= 0.0 && p <= 1.0; };
  if (!probability(detection_probability) || !probability(confusion_probability) ||
      !probability(contact_error_probability) || !probability(plate_detection_probability) ||
      !probability(misread_probability) || !probability(blur_detection_factor) || !probability(score_threshold)) {
    return MakeError(ErrorCode::kInvalidArgument, "detector probabilities must be in [0, 1]");
  }
  if (!(full_rate_distance > 0.0 && max_distance > full_rate_distance)) {
    return MakeError(ErrorCode::kInvalidArgument, "detector needs 0 < full_rate_distance < max_distance");
  }
  if (!(min_height >= 0.0 && full_rate_height > min_height && full_rate_height <= 1.0)) {
    return MakeError(ErrorCode::kInvalidArgument, "detector needs 0 <= min_height < full_rate_height <= 1");
  }
  if (!(min_visible_fraction >= 0.0 && full_visible_fraction > min_visible_fraction && full_visible_fraction <= 1.0)) {
    return MakeError(ErrorCode::kInvalidArgument, "detector needs 0 <= min_visible_fraction < full_visible_fraction <= 1");
  }
  if (!(box_jitter >= 0.0 && false_positives_per_frame >= 0.0 && blur_false_positives_per_frame >= 0.0 &&
        blur_angular_speed > 0.0 && truncation_exponent >= 0.0)) {
    return MakeError(ErrorCode::kInvalidArgument, "detector rates, jitter and exponents must be >= 0");
  }
  if (!(contact_error_min >= 0.0 && contact_error_max >= contact_error_min)) {
    return MakeError(ErrorCode::kInvalidArgument, "detector needs 0 <= contact_error_min <= contact_error_max");
  }
  for (const auto& [name, others] : confusable) {
    for (const std::string& other : others) {
      if (!OfficialCocoClassId(other)) {
        return MakeError(ErrorCode::kInvalidArgument, "confusable class '" + other + "' is not a COCO class");
      }
    }
  }
  return Status::Ok();
}

Result<SimulatedDetector> SimulatedDetector::Create(const SimulatedDetectorOptions& options) {
  if (Status status = options.Validate(); !status.ok()) return status.error();
  return SimulatedDetector(options);
}

double SimulatedDetector::DetectionProbability(double distance, double height_fraction, double inside_fraction,
                                               double visible_fraction) const {
  const SimulatedDetectorOptions& o = options_;
  if (distance >= o.max_distance || height_fraction < o.min_height || visible_fraction < o.min_visible_fraction) return 0.0;
  const double f_distance =
      distance <= o.full_rate_distance ? 1.0 : (o.max_distance - distance) / (o.max_distance - o.full_rate_distance);
  const double f_size = std::min(1.0, (height_fraction - o.min_height) / (o.full_rate_height - o.min_height));
  const double f_visible = std::min(1.0, (visible_fraction - o.min_visible_fraction) /
                                             (o.full_visible_fraction - o.min_visible_fraction));
  const double f_truncation = std::pow(std::clamp(inside_fraction, 0.0, 1.0), o.truncation_exponent);
  return o.detection_probability * f_distance * f_size * f_visible * f_truncation;
}

}  // namespace semnav::sim
