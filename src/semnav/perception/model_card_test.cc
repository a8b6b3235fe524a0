#include "semnav/perception/model_card.h"

#include <gtest/gtest.h>

#include "semnav/core/atomic_file.h"
#include "semnav/core/testing/shared_data.h"

namespace semnav::perception {
namespace {

constexpr const char* kCard = R"(name: test
layout: nanodet
model: files/m.onnx
class_names: files/coco.names
input_width: 320
input_height: 256
colour_order: rgb
mean: [1, 2, 3]
std: [4, 5, 6]
resize: letterbox_centre
interpolation: area
score_threshold: 0.25
rename: {body: person}
anchors:
  - [[1, 2], [3, 4]]
)";

std::filesystem::path Write(const semnav::testing::TemporaryDirectory& dir, const std::string& text) {
  const auto path = dir.path() / "cards" / "card.yaml";
  EXPECT_TRUE(WriteFileAtomically(path, text).ok());
  return path;
}

TEST(ModelCardTest, ReadsEveryFieldAndResolvesPathsAgainstTheCardFolder) {
  semnav::testing::TemporaryDirectory dir;
  auto card = LoadModelCard(Write(dir, kCard));
  ASSERT_TRUE(card.ok()) << card.error().ToString();
  EXPECT_EQ(card->layout, "nanodet");
  EXPECT_EQ(card->model, dir.path() / "cards" / "files" / "m.onnx");
  EXPECT_EQ(card->input_width, 320);
  EXPECT_EQ(card->input_height, 256);
  EXPECT_EQ(card->colour_order, ColourOrder::kRgb);
  EXPECT_EQ(card->mean[2], 3.0);
  EXPECT_EQ(card->std[0], 4.0);
  EXPECT_EQ(card->resize, ResizeMode::kLetterboxCentre);
  EXPECT_EQ(card->interpolation, Interpolation::kArea);
  EXPECT_FLOAT_EQ(card->score_threshold, 0.25F);
  EXPECT_EQ(card->rename.at("body"), "person");
  ASSERT_EQ(card->anchors.size(), 1U);
  EXPECT_FLOAT_EQ(card->anchors[0][1][0], 3.0F);
}

TEST(ModelCardTest, UnknownKeyIsAnErrorNamingKeyAndLine) {
  semnav::testing::TemporaryDirectory dir;
  auto card = LoadModelCard(Write(dir, std::string(kCard) + "nms_treshold: 0.5\n"));
  ASSERT_FALSE(card.ok());
  EXPECT_EQ(card.error().field, "nms_treshold");
  EXPECT_EQ(card.error().line, 16);
  EXPECT_NE(card.error().ToString().find("card.yaml:16: nms_treshold: unknown key"), std::string::npos)
      << card.error().ToString();
}

TEST(ModelCardTest, UnknownLayoutListsTheKnownOnes) {
  semnav::testing::TemporaryDirectory dir;
  std::string text = kCard;
  text.replace(text.find("nanodet"), 7, "yolov99");
  auto card = LoadModelCard(Write(dir, text));
  ASSERT_FALSE(card.ok());
  EXPECT_EQ(card.error().field, "layout");
  EXPECT_EQ(card.error().line, 2);
  EXPECT_NE(card.error().message.find("yolox"), std::string::npos) << card.error().message;
}

TEST(ModelCardTest, BadValuesAndMissingKeys) {
  semnav::testing::TemporaryDirectory dir;
  std::string bad_enum = kCard;
  bad_enum.replace(bad_enum.find("area"), 4, "cubic");
  EXPECT_EQ(LoadModelCard(Write(dir, bad_enum)).error().field, "interpolation");
  std::string bad_std = kCard;
  bad_std.replace(bad_std.find("[4, 5, 6]"), 9, "[4, 0, 6]");
  EXPECT_EQ(LoadModelCard(Write(dir, bad_std)).error().field, "std");
  std::string no_model = kCard;
  no_model.erase(no_model.find("model:"), std::string("model: files/m.onnx\n").size());
  EXPECT_EQ(LoadModelCard(Write(dir, no_model)).error().field, "model");
  EXPECT_EQ(LoadModelCard(Write(dir, "layout: [unclosed\n")).error().code, ErrorCode::kParseError);
  EXPECT_EQ(LoadModelCard(dir.path() / "absent.yaml").error().code, ErrorCode::kNotFound);
}

TEST(ModelCardTest, EveryCommittedCardParses) {
  int cards = 0;
  for (const auto& entry : std::filesystem::directory_iterator(semnav::testing::SourceDir() / "models")) {
    if (entry.path().extension() != ".yaml") continue;
    auto card = LoadModelCard(entry.path());
    EXPECT_TRUE(card.ok()) << card.error().ToString();
    EXPECT_EQ(card->name, entry.path().stem().string());
    ++cards;
  }
  EXPECT_EQ(cards, 11);
}

}  // namespace
}  // namespace semnav::perception
