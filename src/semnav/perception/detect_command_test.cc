// `semnav detect` and `semnav eval-detect` end to end through the built CLI.

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "semnav/core/atomic_file.h"
#include "semnav/core/testing/shared_data.h"

namespace semnav {
namespace {

using testing::CliPath;
using testing::RunCommand;
using testing::SourceDir;

std::string Quote(const std::filesystem::path& p) { return "'" + p.string() + "'"; }

std::string Detect(const std::string& card, const std::string& rest) {
  return Quote(CliPath()) + " detect --threads 1 --model " + Quote(SourceDir() / "models" / card) + " " + rest;
}

void ExpectOneLineError(const testing::CommandResult& r, const std::string& text) {
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(r.output.rfind("semnav: ", 0), 0U) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_NE(r.output.find(text), std::string::npos) << r.output;
}

TEST(DetectCommandTest, OneImageWritesJsonAndAnnotatedImage) {
  SEMNAV_REQUIRE_SHARED_DATA(shared);
  testing::TemporaryDirectory dir;
  const auto r = RunCommand(Detect("yolox-nano.yaml", Quote(shared / "images" / "000000004495.jpg") + " --out " +
                                                          Quote(dir.path() / "a.png") + " --json " +
                                                          Quote(dir.path() / "a.json")));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("FPS"), std::string::npos) << r.output;
  std::ifstream in(dir.path() / "a.json");
  const auto j = nlohmann::ordered_json::parse(in);
  EXPECT_EQ(j.begin().key(), "image");
  ASSERT_EQ(j["detections"].size(), 3U);
  bool tv = false;
  for (const auto& d : j["detections"]) {
    if (d["class"] == "tv") tv = d["class_id"] == 62 && d["box"].size() == 4;
  }
  EXPECT_TRUE(tv) << j.dump();
  for (const char* stage : {"preprocess", "inference", "postprocess", "total"}) {
    EXPECT_TRUE(j["timing_ms"].contains(stage));
  }
  const cv::Mat annotated = cv::imread((dir.path() / "a.png").string());
  EXPECT_EQ(annotated.cols, 500);
  EXPECT_EQ(annotated.rows, 375);
}

TEST(DetectCommandTest, TumFolderGivesAListAndOneImagePerFrame) {
  SEMNAV_REQUIRE_SHARED_DATA(shared);
  testing::TemporaryDirectory dir;
  const auto tum = dir.path() / "tum";
  std::filesystem::create_directories(tum / "rgb");
  std::filesystem::copy_file(shared / "images" / "000000004495.jpg", tum / "rgb" / "1.5.jpg");
  std::filesystem::copy_file(shared / "images" / "000000001503.jpg", tum / "rgb" / "2.0.jpg");
  ASSERT_TRUE(WriteFileAtomically(tum / "rgb.txt", "# timestamp filename\n1.5 rgb/1.5.jpg\n2.0 rgb/2.0.jpg\n").ok());
  const auto r = RunCommand(Detect("yolo-fastest-1.1.yaml", Quote(tum) + " --out " + Quote(dir.path() / "out") +
                                                                " --json " + Quote(dir.path() / "all.json")));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(dir.path() / "all.json");
  const auto j = nlohmann::json::parse(in);
  ASSERT_TRUE(j.is_array());
  EXPECT_EQ(j.size(), 2U);
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "out" / "1.5.png"));
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "out" / "2.0.png"));
  EXPECT_NE(r.output.find("2 frame(s)"), std::string::npos) << r.output;
}

TEST(DetectCommandTest, BadInputsExitTwoWithOneLineAndWriteNothing) {
  SEMNAV_REQUIRE_SHARED_DATA(shared);
  testing::TemporaryDirectory dir;
  const auto corrupt = dir.path() / "corrupt.jpg";
  ASSERT_TRUE(WriteFileAtomically(corrupt, "\xff\xd8\xff\xe0 this is not really a jpeg").ok());
  const auto json = dir.path() / "out.json";
  const auto r = RunCommand(Detect("yolo-fastest-1.1.yaml", Quote(corrupt) + " --json " + Quote(json)));
  ExpectOneLineError(r, "corrupt.jpg: cannot read image");
  EXPECT_FALSE(std::filesystem::exists(json));

  const auto models = shared / "models" / "yolo-fastest-1.1";
  auto card = [&](const std::string& name, const std::string& body) {
    const auto path = dir.path() / name;
    EXPECT_TRUE(WriteFileAtomically(path, body + "class_names: " + (models / "coco.names").string() +
                                              "\ninput_width: 320\ninput_height: 320\n").ok());
    return Quote(CliPath()) + " detect --model " + Quote(path) + " " + Quote(shared / "images" / "dog.jpg");
  };
  const std::string cfg = "config: " + (models / "yolo-fastest-1.1.cfg").string() + "\n";
  ExpectOneLineError(RunCommand(card("layout.yaml", "layout: yolov99\nmodel: x.weights\n")),
                     "layout.yaml:1: layout: unknown layout 'yolov99'");
  ExpectOneLineError(RunCommand(card("missing.yaml", "layout: darknet\n" + cfg + "model: gone.weights\n")),
                     "gone.weights: file not found");
  ExpectOneLineError(
      RunCommand(card("mismatch.yaml",
                      "layout: darknet\n" + cfg + "model: " +
                          (shared / "models" / "yolo-fastest-1.1-body" / "yolo-fastest-1.1_body.weights").string() +
                          "\n")),
      "weights do not match the cfg");
  ExpectOneLineError(RunCommand(card("typo.yaml", "layout: darknet\nmodle: x\n")), "modle: unknown key in model card");
  // Usage errors exit 1.
  EXPECT_EQ(RunCommand(Quote(CliPath()) + " detect " + Quote(corrupt)).exit_code, 1);
}

TEST(DetectCommandTest, EvalDetectPrintsPerClassTableAndMap) {
  SEMNAV_REQUIRE_SHARED_DATA(shared);
  const auto r = RunCommand(Quote(CliPath()) + " eval-detect --threads 1 --model " +
                            Quote(SourceDir() / "models" / "yolo-fastest-1.1.yaml") + " --images " +
                            Quote(shared / "images") + " --labels " + Quote(shared / "images" / "labels"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // shared/models/yolo-fastest-1.1/SOURCE.md: person 5/11, tv 5/8 matched at conf 0.3, IoU 0.5.
  EXPECT_NE(r.output.find("mAP@0.50 = "), std::string::npos) << r.output;
  const auto person = r.output.find("\nperson ");
  ASSERT_NE(person, std::string::npos);
  std::istringstream row(r.output.substr(person + 1));
  std::string name;
  int ground_truth = 0, detections = 0, true_positives = 0;
  row >> name >> ground_truth >> detections >> true_positives;
  EXPECT_EQ(ground_truth, 11);
  EXPECT_EQ(true_positives, 5);
}

}  // namespace
}  // namespace semnav
