#pragma once

// A simulated object detector with the failure modes real CPU YOLO models show in the papers:
//  * misses: the detection probability falls with distance, with small image size, with truncation
//    at the image border and with occlusion (checked against the rendered surface ids);
//  * box jitter on every edge, and class confusion between similar classes (couch/bed/chair,
//    cup/bottle, tv/laptop ...), with lower scores;
//  * false positives: a background rate, plus seed 002's two clusters: motion blur while the robot
//    turns fast (wrong boxes near real objects) and boxes whose bottom edge is off the object's
//    floor contact (the monocular ground-plane projection then lands in the wrong place);
//  * door plates as text detections (class "door plate", text = room number), sometimes misread
//    (one digit changed; seed 003 rejects those against its room-number table).

#include <map>
#include <random>
#include <string>
#include <vector>

#include "semnav/core/error.h"
#include "semnav/core/pinhole_camera.h"
#include "semnav/core/pose3.h"
#include "semnav/messages/image.h"
#include "semnav/sim/scene.h"

namespace semnav::sim {

inline constexpr const char* kDoorPlateClass = "door plate";

struct SimulatedDetectorOptions {
  // Probability of detecting a near, large, fully visible object in a still image.
  double detection_probability = 0.9;
  double full_rate_distance = 3.5;      // m: beyond it the probability falls linearly ...
  double max_distance = 8.0;            // ... to 0 here
  // Box height as a fraction of the image height (so the model holds for any resolution): at least
  // full_rate_height no size penalty, below min_height never detected (7 / 29 px at 480 rows).
  double full_rate_height = 0.06;
  double min_height = 0.015;
  double min_visible_fraction = 0.3;    // visible / unoccluded pixels below this: missed
  double full_visible_fraction = 0.7;   // at and above: no occlusion penalty (linear in between)
  double truncation_exponent = 2.0;     // probability *= (fraction of the box inside the image)^k
  double box_jitter = 0.04;             // sigma of each box edge, fraction of the box side
  double confusion_probability = 0.06;  // a detected object is labelled as a similar class
  // Similar classes for confusion (class -> what it may be mistaken for).
  std::map<std::string, std::vector<std::string>> confusable = {
      {"chair", {"couch", "bench"}},    {"couch", {"chair", "bed"}},     {"bed", {"couch"}},
      {"cup", {"bottle", "vase"}},      {"bottle", {"cup", "vase"}},     {"vase", {"bottle", "cup"}},
      {"tv", {"laptop", "microwave"}},  {"laptop", {"tv", "keyboard"}},  {"microwave", {"oven", "tv"}},
      {"refrigerator", {"oven"}},       {"book", {"laptop"}},            {"sink", {"toilet"}},
      {"toilet", {"sink"}},             {"dining table", {"bed", "bench"}}, {"potted plant", {"vase"}},
      {"clock", {"tv"}}};
  double false_positives_per_frame = 0.05;  // background false positives, Poisson mean per image
  // Seed 002 cluster 1: motion blur while turning faster than this.
  double blur_angular_speed = 0.4;          // rad/s
  double blur_false_positives_per_frame = 1.0;  // Poisson mean per blurred image
  double blur_detection_factor = 0.8;       // detection probability multiplier while blurred
  // Seed 002 cluster 2: the bottom edge off the floor contact, by a fraction of the box height.
  double contact_error_probability = 0.2;
  double contact_error_min = 0.08;
  double contact_error_max = 0.3;
  double score_threshold = 0.25;            // detections scoring less are dropped
  // Door plates (text detections).
  double plate_detection_probability = 0.8;
  double plate_max_distance = 4.5;          // m
  double plate_min_height_px = 6.0;
  double plate_max_view_angle = 1.1;        // rad between the viewing ray and the plate's normal
  double misread_probability = 0.1;         // one digit of the number changed
  Status Validate() const;
};

// Why a detection exists (ground truth, written to the dataset next to each detection).
enum class DetectionSource { kTrue, kConfused, kContactError, kBackground, kMotionBlur, kDoorPlate, kMisreadPlate };
const char* DetectionSourceName(DetectionSource source);

struct SimulatedDetection {
  msg::Detection2D detection;
  DetectionSource source = DetectionSource::kTrue;
  int object_id = -1;   // World::objects id for object detections, door index for plates, else -1
};

class SimulatedDetector {
 public:
  // Fails when the options are invalid.
  static Result<SimulatedDetector> Create(const SimulatedDetectorOptions& options);

  // Detections in one image rendered by scene.Render (ids and pixel counts), taken from
  // T_world_camera while the robot turns at `angular_speed` rad/s.
  std::vector<SimulatedDetection> Detect(const Scene& scene, const PinholeCamera& camera, const Pose3& T_world_camera,
                                         const RenderOutput& render, double angular_speed, Time stamp,
                                         std::mt19937_64& rng) const;

  const SimulatedDetectorOptions& options() const { return options_; }

  // Probability that a box `height_fraction` of the image tall, `distance` m away, `inside_fraction` inside the image and
  // `visible_fraction` unoccluded is detected (not blurred). Exposed for tests.
  double DetectionProbability(double distance, double height_fraction, double inside_fraction, double visible_fraction) const;

 private:
  explicit SimulatedDetector(const SimulatedDetectorOptions& options) : options_(options) {}
  SimulatedDetectorOptions options_;
};

}  // namespace semnav::sim
