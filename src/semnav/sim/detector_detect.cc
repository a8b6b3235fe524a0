// SimulatedDetector::Detect: true detections with their errors, then false positives.

#include <algorithm>
#include <cmath>

#include "semnav/sim/detector.h"
#include "semnav/core/coco_classes.h"

namespace semnav::sim {
namespace {

constexpr const char* kBackgroundClasses[] = {"chair", "couch", "potted plant", "bed", "dining table", "tv",
                                              "laptop", "bottle", "cup", "book", "refrigerator", "clock",
                                              "vase", "sink", "person"};

struct Box2 {
  double u0 = 0, v0 = 0, u1 = 0, v1 = 0;
  double width() const { return u1 - u0; }
  double height() const { return v1 - v0; }
  double area() const { return std::max(0.0, width()) * std::max(0.0, height()); }
};

std::optional<Box2> ProjectBox(const SceneBox& box, const PinholeCamera& camera, const Pose3& T_camera_world) {
  Box2 s{1e300, 1e300, -1e300, -1e300};
  for (int corner = 0; corner < 8; ++corner) {
    const double lx = (corner & 1 ? 1 : -1) * box.half.x();
    const double ly = (corner & 2 ? 1 : -1) * box.half.y();
    const double lz = (corner & 4 ? 1 : -1) * box.half.z();
    const Eigen::Vector3d p = T_camera_world * Eigen::Vector3d(box.center.x() + box.cos_yaw * lx - box.sin_yaw * ly,
                                                               box.center.y() + box.sin_yaw * lx + box.cos_yaw * ly,
                                                               box.center.z() + lz);
    if (p.z() < 0.1) return std::nullopt;  // a corner behind or at the camera: no sensible box
    const Eigen::Vector2d px = *camera.Project(p);
    s.u0 = std::min(s.u0, px.x());
    s.v0 = std::min(s.v0, px.y());
    s.u1 = std::max(s.u1, px.x());
    s.v1 = std::max(s.v1, px.y());
  }
  return s;
}

Box2 Clip(const PinholeCamera& camera, Box2 b) {
  b.u0 = std::clamp(b.u0, 0.0, static_cast<double>(camera.width()));
  b.u1 = std::clamp(b.u1, 0.0, static_cast<double>(camera.width()));
  b.v0 = std::clamp(b.v0, 0.0, static_cast<double>(camera.height()));
  b.v1 = std::clamp(b.v1, 0.0, static_cast<double>(camera.height()));
  return b;
}

SimulatedDetection Make(const Box2& b, const std::string& class_name, double score, Time stamp,
                        DetectionSource source, int object_id) {
  SimulatedDetection out;
  msg::Detection2D& d = out.detection;
  d.header.stamp = stamp;
  d.header.frame_id = msg::kCameraOpticalFrame;
  d.bbox = msg::BoundingBox2D::FromXywh(b.u0, b.v0, b.width(), b.height());
  d.class_name = class_name;
  d.class_id = class_name == kDoorPlateClass ? -1 : OfficialCocoClassId(class_name).value_or(-1);
  d.score = std::clamp(score, 0.01, 0.99);
  out.source = source;
  out.object_id = object_id;
  return out;
}

std::string Misread(const std::string& number, std::mt19937_64& rng) {
  std::vector<std::size_t> digits;
  for (std::size_t i = 0; i < number.size(); ++i) {
    if (number[i] >= '0' && number[i] <= '9') digits.push_back(i);
  }
  if (digits.empty()) return number + "?";
  std::string text = number;
  const std::size_t at = digits[std::uniform_int_distribution<std::size_t>(0, digits.size() - 1)(rng)];
  const int shift = std::uniform_int_distribution<int>(1, 9)(rng);
  text[at] = static_cast<char>('0' + (text[at] - '0' + shift) % 10);
  return text;
}

int Poisson(double mean, std::mt19937_64& rng) {
  return mean > 0.0 ? std::poisson_distribution<int>(mean)(rng) : 0;
}

// A random box of 20 .. 40 % of the image height somewhere in the image.
Box2 RandomBox(const PinholeCamera& camera, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const double h = camera.height() * (0.08 + 0.3 * uniform(rng));
  const double w = h * (0.5 + 1.5 * uniform(rng));
  const double u = uniform(rng) * (camera.width() - w);
  const double v = uniform(rng) * (camera.height() - h);
  return {u, v, u + w, v + h};
}

}  // namespace

std::vector<SimulatedDetection> SimulatedDetector::Detect(const Scene& scene, const PinholeCamera& camera,
                                                          const Pose3& T_world_camera, const RenderOutput& render,
                                                          double angular_speed, Time stamp,
                                                          std::mt19937_64& rng) const {
  const SimulatedDetectorOptions& o = options_;
  const Pose3 T_camera_world = T_world_camera.inverse();
  const Eigen::Vector3d camera_position = T_world_camera.translation();
  const bool blurred = std::abs(angular_speed) > o.blur_angular_speed;
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::normal_distribution<double> unit(0.0, 1.0);
  std::vector<SimulatedDetection> out;
  std::vector<std::pair<Box2, std::string>> in_view;  // visible objects, for blur false positives
  const World& world = scene.world();
  for (std::size_t b = 0; b < scene.boxes().size(); ++b) {
    const SceneBox& box = scene.boxes()[b];
    const int unoccluded = render.unoccluded_pixels[b];
    if (unoccluded == 0 || box.kind == SurfaceKind::kWall) continue;
    const std::optional<Box2> full = ProjectBox(box, camera, T_camera_world);
    if (!full) continue;
    const Box2 clipped = Clip(camera, *full);
    if (clipped.area() < 4.0) continue;
    const double visible = static_cast<double>(render.visible_pixels[b]) / unoccluded;
    const double distance = (box.center - camera_position).norm();
    if (box.kind == SurfaceKind::kDoorPlate) {
      const Door& door = world.doors[static_cast<std::size_t>(box.ref)];
      const Eigen::Vector3d normal(box.cos_yaw, box.sin_yaw, 0.0);
      const double view_angle = std::acos(std::clamp(normal.dot((camera_position - box.center).normalized()), -1.0, 1.0));
      if (distance > o.plate_max_distance || clipped.height() < o.plate_min_height_px ||
          view_angle > o.plate_max_view_angle || visible < o.full_visible_fraction ||
          uniform(rng) >= o.plate_detection_probability * (blurred ? o.blur_detection_factor : 1.0)) {
        continue;
      }
      const bool misread = uniform(rng) < o.misread_probability;
      SimulatedDetection d = Make(clipped, kDoorPlateClass, 0.6 + 0.35 * uniform(rng), stamp,
                                  misread ? DetectionSource::kMisreadPlate : DetectionSource::kDoorPlate, box.ref);
      d.detection.text = misread ? Misread(door.room_number, rng) : door.room_number;
      out.push_back(std::move(d));
      continue;
    }
    const WorldObject& object = world.objects[static_cast<std::size_t>(box.ref)];
    if (visible >= o.min_visible_fraction) in_view.emplace_back(clipped, object.class_name);
    const double quality =
        DetectionProbability(distance, clipped.height() / camera.height(), clipped.area() / full->area(), visible);
    const double p = quality * (blurred ? o.blur_detection_factor : 1.0);
    if (uniform(rng) >= p) continue;
    Box2 noisy = clipped;
    noisy.u0 += o.box_jitter * clipped.width() * unit(rng);
    noisy.u1 += o.box_jitter * clipped.width() * unit(rng);
    noisy.v0 += o.box_jitter * clipped.height() * unit(rng);
    noisy.v1 += o.box_jitter * clipped.height() * unit(rng);
    DetectionSource source = DetectionSource::kTrue;
    if (uniform(rng) < o.contact_error_probability) {
      // The bottom edge misses the floor contact: above it (cut short) or below it (shadow, floor).
      const double shift = o.contact_error_min + (o.contact_error_max - o.contact_error_min) * uniform(rng);
      noisy.v1 += (uniform(rng) < 0.5 ? -1.0 : 1.0) * shift * clipped.height();
      source = DetectionSource::kContactError;
    }
    std::string label = object.class_name;
    double score = 0.35 + 0.6 * quality / std::max(1e-9, o.detection_probability) + 0.04 * unit(rng);
    const auto similar = o.confusable.find(label);
    if (uniform(rng) < o.confusion_probability && similar != o.confusable.end() && !similar->second.empty()) {
      label = similar->second[std::uniform_int_distribution<std::size_t>(0, similar->second.size() - 1)(rng)];
      score *= 0.75;
      source = DetectionSource::kConfused;
    }
    if (blurred) score *= 0.85;
    noisy = Clip(camera, noisy);
    if (noisy.width() < 2.0 || noisy.height() < 2.0 || score < o.score_threshold) continue;
    out.push_back(Make(noisy, label, score, stamp, source, object.id));
  }
  const int background = Poisson(o.false_positives_per_frame, rng);
  for (int i = 0; i < background; ++i) {
    const std::size_t c = std::uniform_int_distribution<std::size_t>(0, std::size(kBackgroundClasses) - 1)(rng);
    out.push_back(Make(RandomBox(camera, rng), kBackgroundClasses[c], o.score_threshold + 0.3 * uniform(rng), stamp,
                       DetectionSource::kBackground, -1));
  }
  const int blur = blurred ? Poisson(o.blur_false_positives_per_frame, rng) : 0;
  for (int i = 0; i < blur; ++i) {
    // Seed 002: blurred frames put wrong boxes on background near the real objects, which plot as a
    // cluster of false positives around each object.
    Box2 box = RandomBox(camera, rng);
    std::string label = kBackgroundClasses[std::uniform_int_distribution<std::size_t>(0, std::size(kBackgroundClasses) - 1)(rng)];
    if (!in_view.empty()) {
      const auto& [near, near_class] = in_view[std::uniform_int_distribution<std::size_t>(0, in_view.size() - 1)(rng)];
      const double scale = 0.6 + 0.8 * uniform(rng);
      const double du = near.width() * 0.6 * unit(rng);
      const double dv = near.height() * 0.6 * unit(rng);
      const double cu = 0.5 * (near.u0 + near.u1) + du;
      const double cv = 0.5 * (near.v0 + near.v1) + dv;
      box = {cu - 0.5 * scale * near.width(), cv - 0.5 * scale * near.height(), cu + 0.5 * scale * near.width(),
             cv + 0.5 * scale * near.height()};
      const auto similar = o.confusable.find(near_class);
      label = (uniform(rng) < 0.5 || similar == o.confusable.end()) ? near_class : similar->second.front();
    }
    box = Clip(camera, box);
    if (box.width() < 2.0 || box.height() < 2.0) continue;
    out.push_back(Make(box, label, o.score_threshold + 0.35 * uniform(rng), stamp, DetectionSource::kMotionBlur, -1));
  }
  return out;
}

}  // namespace semnav::sim
