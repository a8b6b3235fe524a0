#include "semnav/sim/detector.h"

#include <gtest/gtest.h>

#include <cmath>

#include "semnav/core/angle.h"
#include "semnav/core/frames.h"

namespace semnav::sim {
namespace {

constexpr int kFrames = 4000;

WorldObject Object(const std::string& name, int class_id, Eigen::Vector3d position, Eigen::Vector3d size) {
  WorldObject o;
  o.class_name = name;
  o.class_id = class_id;
  o.position = position;
  o.size = size;
  return o;
}

// A tv standing 2.5 m in front of the camera (x forward), optionally a door plate beside it.
World TvWorld(double distance = 2.5, double lateral = 0.0) {
  World world;
  world.objects.push_back(Object("tv", 62, {distance, lateral, 0.5}, {0.1, 1.0, 0.6}));
  world.objects.back().id = 0;
  Door door;
  door.room_number = "805";
  door.plate_facing_yaw = kPi;  // facing the camera
  door.plate_center = {2.0, 0.9, 1.2};
  world.doors.push_back(door);
  return world;
}

struct Rates {
  double hit = 0.0, confused = 0.0, contact = 0.0, background = 0.0, blur = 0.0, plates = 0.0, misread = 0.0;
  double true_score = 0.0, false_score = 0.0;
};

Rates Measure(const World& world, const SimulatedDetectorOptions& options, double angular_speed) {
  const Scene scene(world);
  const PinholeCamera camera = PinholeCamera::Create({320, 240, 262.5, 262.5, 159.5, 119.5, {}}).ValueOrThrow();
  const Pose3 T_world_camera = CameraMountFromTilt({0, 0, 0.9}, DegToRad(5.0));
  RenderOutput render;
  scene.Render(camera, T_world_camera, false, 40.0, render);
  const SimulatedDetector detector = SimulatedDetector::Create(options).ValueOrThrow();
  std::mt19937_64 rng(42);
  Rates r;
  int hits = 0, false_positives = 0;
  for (int i = 0; i < kFrames; ++i) {
    for (const SimulatedDetection& d : detector.Detect(scene, camera, T_world_camera, render, angular_speed, Time(), rng)) {
      switch (d.source) {
        case DetectionSource::kTrue: ++hits; r.true_score += d.detection.score; break;
        case DetectionSource::kConfused: ++hits; ++r.confused; break;
        case DetectionSource::kContactError: ++hits; ++r.contact; break;
        case DetectionSource::kBackground: ++r.background; ++false_positives; r.false_score += d.detection.score; break;
        case DetectionSource::kMotionBlur: ++r.blur; ++false_positives; r.false_score += d.detection.score; break;
        case DetectionSource::kDoorPlate: ++r.plates; EXPECT_EQ(d.detection.text, "805"); break;
        case DetectionSource::kMisreadPlate: {
          ++r.plates;
          ++r.misread;
          int changed = 0;
          for (int c = 0; c < 3; ++c) changed += d.detection.text[c] != "805"[c];
          EXPECT_EQ(changed, 1) << d.detection.text;
          break;
        }
      }
      if (d.source != DetectionSource::kDoorPlate && d.source != DetectionSource::kMisreadPlate) {
        EXPECT_GE(d.detection.score, options.score_threshold);
        EXPECT_GE(d.detection.bbox.min_x(), 0.0);
        EXPECT_LE(d.detection.bbox.max_x(), camera.width());
      }
    }
  }
  r.true_score /= std::max(1.0, hits - r.confused - r.contact);
  r.false_score /= std::max(1, false_positives);
  r.confused /= std::max(1, hits);
  r.contact /= std::max(1, hits);
  r.misread /= std::max(1.0, r.plates);
  r.hit = static_cast<double>(hits) / kFrames;
  r.background /= kFrames;
  r.blur /= kFrames;
  r.plates /= kFrames;
  return r;
}

SimulatedDetectorOptions TestOptions() {
  SimulatedDetectorOptions o;
  o.false_positives_per_frame = 0.5;  // more false positives than the default, for statistics
  return o;
}

TEST(SimulatedDetectorTest, RatesOfAStillFrameMatchTheOptions) {
  const SimulatedDetectorOptions o = TestOptions();
  const Rates r = Measure(TvWorld(), o, 0.0);
  // Binomial / Poisson 3-4 sigma bands over 4000 frames.
  EXPECT_NEAR(r.hit, o.detection_probability, 0.02);
  EXPECT_NEAR(r.confused, o.confusion_probability, 0.015);
  EXPECT_NEAR(r.contact, o.contact_error_probability * (1.0 - o.confusion_probability), 0.025);
  EXPECT_NEAR(r.background, o.false_positives_per_frame, 0.05);
  EXPECT_EQ(r.blur, 0.0);  // not turning: no motion blur
  EXPECT_NEAR(r.plates, o.plate_detection_probability, 0.025);
  EXPECT_NEAR(r.misread, o.misread_probability, 0.02);
  EXPECT_GT(r.true_score, r.false_score + 0.2);
}

TEST(SimulatedDetectorTest, TurningFastBlursAndAddsFalsePositives) {
  const SimulatedDetectorOptions o = TestOptions();
  const Rates r = Measure(TvWorld(), o, 1.0);
  EXPECT_NEAR(r.hit, o.detection_probability * o.blur_detection_factor, 0.025);
  EXPECT_NEAR(r.blur, o.blur_false_positives_per_frame, 0.07);
  const Rates slow = Measure(TvWorld(), o, 0.5 * o.blur_angular_speed);
  EXPECT_EQ(slow.blur, 0.0);
}

TEST(SimulatedDetectorTest, FarObjectsFollowTheDistanceModel) {
  SimulatedDetectorOptions o = TestOptions();
  o.false_positives_per_frame = 0.0;
  const SimulatedDetector detector = SimulatedDetector::Create(o).ValueOrThrow();
  // Analytic model: full rate up close, linear fall to zero at max_distance, size and occlusion terms.
  EXPECT_DOUBLE_EQ(detector.DetectionProbability(2.0, 0.5, 1.0, 1.0), o.detection_probability);
  EXPECT_DOUBLE_EQ(detector.DetectionProbability(0.5 * (o.full_rate_distance + o.max_distance), 0.5, 1.0, 1.0),
                   0.5 * o.detection_probability);
  EXPECT_EQ(detector.DetectionProbability(o.max_distance + 0.1, 0.5, 1.0, 1.0), 0.0);
  EXPECT_EQ(detector.DetectionProbability(2.0, 0.9 * o.min_height, 1.0, 1.0), 0.0);
  EXPECT_NEAR(detector.DetectionProbability(2.0, 0.5 * (o.min_height + o.full_rate_height), 1.0, 1.0),
              0.5 * o.detection_probability, 1e-12);
  EXPECT_EQ(detector.DetectionProbability(2.0, 0.5, 1.0, o.min_visible_fraction - 0.01), 0.0);
  EXPECT_NEAR(detector.DetectionProbability(2.0, 0.5, 0.5, 1.0), o.detection_probability * 0.25, 1e-12);
  // Sampled rate at 6 m matches the model (distance term, the tv being ~26 of 240 px tall there).
  const double distance = 6.0;
  const double height_fraction = 262.5 * 0.6 / distance / 240.0;
  const double expected = detector.DetectionProbability(distance, height_fraction, 1.0, 1.0);
  EXPECT_GT(expected, 0.1);
  EXPECT_LT(expected, 0.5);
  EXPECT_NEAR(Measure(TvWorld(distance), o, 0.0).hit, expected, 0.03);
  EXPECT_EQ(Measure(TvWorld(o.max_distance + 0.5), o, 0.0).hit, 0.0);
}

TEST(SimulatedDetectorTest, OccludedAndTruncatedObjects) {
  SimulatedDetectorOptions o = TestOptions();
  o.false_positives_per_frame = 0.0;
  World hidden = TvWorld();
  hidden.objects.push_back(Object("refrigerator", 72, {1.9, 0.0, 0.0}, {0.4, 1.4, 1.2}));
  hidden.objects.back().id = 1;
  const Rates occluded = Measure(hidden, o, 0.0);
  // The refrigerator in front is seen, the tv behind it never.
  EXPECT_NEAR(occluded.hit, o.detection_probability, 0.02);
  // Half outside the image: the rate falls with (inside fraction)^2. The tv's centre on the image's
  // right edge: ~half of it is inside.
  const double half_width = 2.5 * 159.5 / 262.5;
  const Rates truncated = Measure(TvWorld(2.5, -half_width), o, 0.0);
  EXPECT_LT(truncated.hit, 0.5 * o.detection_probability);
  EXPECT_GT(truncated.hit, 0.1 * o.detection_probability);
}

TEST(SimulatedDetectorTest, InvalidOptionsAreRejected) {
  SimulatedDetectorOptions o;
  o.detection_probability = 1.5;
  EXPECT_FALSE(SimulatedDetector::Create(o).ok());
  o = SimulatedDetectorOptions{};
  o.max_distance = o.full_rate_distance;
  EXPECT_FALSE(SimulatedDetector::Create(o).ok());
  o = SimulatedDetectorOptions{};
  o.confusable["cup"] = {"mug"};
  EXPECT_FALSE(SimulatedDetector::Create(o).ok());
}

}  // namespace
}  // namespace semnav::sim
