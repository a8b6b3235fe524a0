// Every shared model, end to end through its committed card, reproduces the detections recorded
// with OpenCV 4.6 in ../shared/models/reference_detections_opencv46.json: same class, IoU >= 0.9,
// score within 0.02, and nothing extra at score >= 0.3.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <set>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "semnav/core/testing/shared_data.h"
#include "semnav/core/coco_classes.h"
#include "semnav/perception/detector.h"
#include "semnav/perception/nms.h"
#include "semnav/perception/testing/shared_models.h"

namespace semnav::perception {
namespace {

constexpr float kMinIou = 0.9F;
constexpr float kScoreTolerance = 0.02F;
constexpr float kThreshold = 0.3F;

struct Reference {
  std::string name;
  float score;
  cv::Rect2f box;
};

// Greedy one-to-one matching; reports what is left over on each side.
void CompareFrame(const std::vector<Reference>& expected, const std::vector<msg::Detection2D>& got,
                  const std::string& where) {
  std::vector<bool> used(got.size(), false);
  for (const Reference& r : expected) {
    int match = -1;
    for (size_t i = 0; i < got.size() && match < 0; ++i) {
      const auto& d = got[i];
      // The reference stores x, y, w, h rounded to whole pixels; round ours the same way, or a
      // 11x24 px bottle could miss IoU 0.9 on rounding alone.
      const cv::Rect2f box(
          std::round(static_cast<float>(d.bbox.min_x())), std::round(static_cast<float>(d.bbox.min_y())),
          std::round(static_cast<float>(d.bbox.size_x)), std::round(static_cast<float>(d.bbox.size_y)));
      if (!used[i] && d.class_name == r.name && IntersectionOverUnion(box, r.box) >= kMinIou &&
          std::abs(static_cast<float>(d.score) - r.score) <= kScoreTolerance) {
        match = static_cast<int>(i);
      }
    }
    if (match >= 0) {
      used[static_cast<size_t>(match)] = true;
    } else {
      // A reference box right at the threshold may fall just below it here (score tolerance).
      EXPECT_LT(r.score, kThreshold + kScoreTolerance)
          << where << ": reference " << r.name << " " << r.score << " [" << r.box.x << ", " << r.box.y << ", "
          << r.box.width << ", " << r.box.height << "] not found";
    }
  }
  for (size_t i = 0; i < got.size(); ++i) {
    if (used[i]) continue;
    EXPECT_LT(got[i].score, kThreshold + kScoreTolerance)
        << where << ": extra " << got[i].class_name << " " << got[i].score << " [" << got[i].bbox.min_x() << ", "
        << got[i].bbox.min_y() << ", " << got[i].bbox.size_x << ", " << got[i].bbox.size_y << "]";
  }
}

TEST(ReferenceDetectionsTest, EveryModelMatchesOpenCv46Reference) {
  SEMNAV_REQUIRE_SHARED_DATA(shared);
  std::ifstream in(shared / "models" / "reference_detections_opencv46.json");
  ASSERT_TRUE(in) << "reference_detections_opencv46.json missing";
  const nlohmann::json reference = nlohmann::json::parse(in);
#ifdef SEMNAV_SANITIZED
  // ~10x slower under ASan: two images per model still run every decoder end to end.
  const std::set<std::string> subset = {"000000004495.jpg", "000000000139.jpg"};
#endif
  int frames = 0;
  for (const std::string& model : testing::SharedModelNames()) {
    ASSERT_TRUE(reference["models"].contains(model)) << model;
    DetectorOptions options;
    options.num_threads = 1;
    auto detector = CreateDetector(testing::LoadSharedModelCard(shared, model), options);
    ASSERT_TRUE(detector.ok()) << detector.error().ToString();
    for (const auto& [image, dets] : reference["models"][model]["images"].items()) {
#ifdef SEMNAV_SANITIZED
      if (subset.count(image) == 0) continue;
#endif
      std::vector<Reference> expected;
      for (const auto& d : dets) {
        const auto b = d[2];
        expected.push_back({CanonicalClassName(d[0].get<std::string>()), d[1].get<float>(),
                            cv::Rect2f(b[0].get<float>(), b[1].get<float>(), b[2].get<float>(), b[3].get<float>())});
      }
      const cv::Mat bgr = cv::imread((shared / "images" / image).string());
      ASSERT_FALSE(bgr.empty()) << image;
      auto frame = (*detector)->Detect(bgr);
      ASSERT_TRUE(frame.ok()) << frame.error().ToString();
      CompareFrame(expected, frame->detections, model + " / " + image);
      ++frames;
    }
  }
  EXPECT_GT(frames, 11);
}

}  // namespace
}  // namespace semnav::perception
