// The detectors on the real shared models: every card loads and finds what the model is documented
// to find on 000000004495.jpg (IoU >= 0.5 with the COCO labels), options work, and each bad input
// is one clear error.

#include "semnav/perception/detector.h"

#include <gtest/gtest.h>

#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <set>

#include "semnav/core/atomic_file.h"
#include "semnav/core/testing/shared_data.h"
#include "semnav/core/coco_classes.h"
#include "semnav/perception/nms.h"
#include "semnav/perception/testing/shared_models.h"

namespace semnav::perception {
namespace {

DetectorOptions OneThread() {
  DetectorOptions o;
  o.num_threads = 1;
  return o;
}

// The COCO classes of the 4495 labels (chair, couch, tv) that a model finds with IoU >= 0.5.
std::set<std::string> FoundLabels(const std::filesystem::path& shared, const DetectionFrame& frame, int w, int h) {
  std::set<std::string> found;
  for (const auto& gt : testing::ReadYoloLabels(shared / "images" / "labels" / "000000004495.txt", w, h)) {
    const std::string name(CocoClassNames()[static_cast<size_t>(gt.class_id)]);
    for (const auto& d : frame.detections) {
      const cv::Rect2f box(static_cast<float>(d.bbox.min_x()), static_cast<float>(d.bbox.min_y()),
                           static_cast<float>(d.bbox.size_x), static_cast<float>(d.bbox.size_y));
      if (d.class_name == name && IntersectionOverUnion(box, {gt.x, gt.y, gt.width, gt.height}) >= 0.5F) {
        found.insert(name);
      }
    }
  }
  return found;
}

TEST(DetectorSharedTest, EveryModelLoadsAndFindsWhatItIsDocumentedToFind) {
  SEMNAV_REQUIRE_SHARED_DATA(shared);
  const cv::Mat image = cv::imread((shared / "images" / "000000004495.jpg").string());
  ASSERT_FALSE(image.empty());
  // From each SOURCE.md: these four cannot find all three. yolo-fastestv2 and the MobileNetV2-YOLOv3
  // call the couch "bed" (and the latter misses the tv); the VOC model finds only the tv here; the
  // person-only model has none of these classes.
  const std::map<std::string, std::set<std::string>> exceptions = {
      {"yolo-fastestv2", {"chair", "tv"}},
      {"mobilenetv2-yolov3-nano-coco", {"chair"}},
      {"mobilenetv2-yolo-fastest-voc", {"tv"}},
      {"yolo-fastest-1.1-body", {}}};
  for (const std::string& model : testing::SharedModelNames()) {
    SCOPED_TRACE(model);
    auto detector = CreateDetector(testing::LoadSharedModelCard(shared, model), OneThread());
    ASSERT_TRUE(detector.ok()) << detector.error().ToString();
    auto frame = (*detector)->Detect(image);
    ASSERT_TRUE(frame.ok()) << frame.error().ToString();
    const auto it = exceptions.find(model);
    const std::set<std::string> expected =
        it == exceptions.end() ? std::set<std::string>{"chair", "couch", "tv"} : it->second;
    EXPECT_EQ(FoundLabels(shared, *frame, image.cols, image.rows), expected);
    EXPECT_GT(frame->timing.inference_ms, 0.0);
    EXPECT_NEAR(frame->timing.total_ms,
                frame->timing.preprocess_ms + frame->timing.inference_ms + frame->timing.postprocess_ms, 1e-6);
  }
}

TEST(DetectorSharedTest, OfficialNamesAllowListThresholdAndImageMessages) {
  SEMNAV_REQUIRE_SHARED_DATA(shared);
  const cv::Mat image = cv::imread((shared / "images" / "000000004495.jpg").string());
  // The VOC model's names file says "tvmonitor": reported as COCO "tv", id 62.
  auto voc = CreateDetector(testing::LoadSharedModelCard(shared, "mobilenetv2-yolo-fastest-voc"), OneThread());
  ASSERT_TRUE(voc.ok()) << voc.error().ToString();
  auto voc_frame = (*voc)->Detect(image);
  ASSERT_TRUE(voc_frame.ok());
  ASSERT_FALSE(voc_frame->detections.empty());
  EXPECT_EQ(voc_frame->detections[0].class_name, "tv");
  EXPECT_EQ(voc_frame->detections[0].class_id, 62);

  DetectorOptions only_tv = OneThread();
  only_tv.allowed_classes = {"tvmonitor"};
  only_tv.score_threshold = 0.5F;
  auto yolox = CreateDetector(testing::LoadSharedModelCard(shared, "yolox-nano"), only_tv);
  ASSERT_TRUE(yolox.ok()) << yolox.error().ToString();
  msg::Image message;
  message.encoding = "rgb8";
  cv::cvtColor(image, message.data, cv::COLOR_BGR2RGB);
  message.header.stamp = Time::FromSeconds(12.5);
  message.header.frame_id = "camera_optical";
  auto frame = (*yolox)->Detect(message);
  ASSERT_TRUE(frame.ok());
  ASSERT_EQ(frame->detections.size(), 1U);
  EXPECT_EQ(frame->detections[0].class_name, "tv");
  EXPECT_NEAR(frame->detections[0].score, 0.85, 0.02);
  EXPECT_EQ(frame->detections[0].header.frame_id, "camera_optical");
  EXPECT_EQ(frame->detections[0].header.stamp, Time::FromSeconds(12.5));

  DetectorOptions unknown = OneThread();
  unknown.allowed_classes = {"unicorn"};
  auto bad = CreateDetector(testing::LoadSharedModelCard(shared, "yolox-nano"), unknown);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("unicorn"), std::string::npos);
  EXPECT_FALSE((*yolox)->Detect(cv::Mat()).ok());
}

TEST(DetectorSharedTest, BadFilesGiveOneLineErrorsNamingTheFile) {
  SEMNAV_REQUIRE_SHARED_DATA(shared);
  semnav::testing::TemporaryDirectory dir;
  const ModelCard good = testing::LoadSharedModelCard(shared, "yolo-fastest-1.1");
  auto expect_error = [](const ModelCard& card, const std::string& file, const std::string& text) {
    auto d = CreateDetector(card, OneThread());
    ASSERT_FALSE(d.ok()) << text;
    const std::string line = d.error().ToString();
    EXPECT_EQ(line.find('\n'), std::string::npos) << line;
    EXPECT_NE(line.find(file), std::string::npos) << line;
    EXPECT_NE(line.find(text), std::string::npos) << line;
  };
  ModelCard missing = good;
  missing.model = dir.path() / "absent.weights";
  expect_error(missing, "absent.weights", "not found");

  ModelCard mismatched = good;
  mismatched.model = shared / "models" / "yolo-fastest-1.1-body" / "yolo-fastest-1.1_body.weights";
  expect_error(mismatched, "yolo-fastest-1.1_body.weights", "do not match the cfg");

  std::ifstream names_in(good.class_names);
  std::string names, line;
  for (int i = 0; i < 79 && std::getline(names_in, line); ++i) names += line + "\n";
  ModelCard short_names = good;
  short_names.class_names = dir.path() / "79.names";
  ASSERT_TRUE(WriteFileAtomically(short_names.class_names, names).ok());
  expect_error(short_names, "79.names", "has 79 names but the model outputs 80 classes");

  ModelCard onnx_short = testing::LoadSharedModelCard(shared, "yolox-nano");
  onnx_short.class_names = short_names.class_names;
  expect_error(onnx_short, "79.names", "has 79 names but the model outputs 80 classes");

  // (A wrong input size is no error for these fully convolutional ONNX files: OpenCV reshapes them
  // and the decoders follow the grid. A wrong layout is.)
  ModelCard wrong_layout = testing::LoadSharedModelCard(shared, "yolox-nano");
  wrong_layout.layout = "nanodet";
  expect_error(wrong_layout, "yolox_nano.onnx", "layout 'nanodet' expects");

  ModelCard not_a_model = testing::LoadSharedModelCard(shared, "fastestdet");
  not_a_model.model = shared / "models" / "fastestdet" / "coco.names";
  expect_error(not_a_model, "coco.names", "cannot load");
}

}  // namespace
}  // namespace semnav::perception
