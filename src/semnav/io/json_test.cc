#include "semnav/io/json.h"

#include <gtest/gtest.h>

#include <fstream>

#include "semnav/core/atomic_file.h"
#include "semnav/core/testing/shared_data.h"

namespace semnav::io {
namespace {

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const SemnavError& e) {
    return e.what();
  }
  return "";
}

TEST(Json, ReadsFieldsAndNamesThePathOfABadOne) {
  semnav::testing::TemporaryDirectory dir;
  const auto path = dir.path() / "run.json";
  std::ofstream(path) << R"({"resolution": 0.05, "name": "intel", "objects": [{"position": [1, 2, "x"]}], "on": true})";
  const JsonFile file = ReadJsonFile(path).value();
  const JsonValue root = file.root();
  EXPECT_DOUBLE_EQ(root["resolution"].Number(), 0.05);
  EXPECT_EQ(root["name"].String(), "intel");
  EXPECT_TRUE(root["on"].Bool());
  EXPECT_DOUBLE_EQ(root["missing"].NumberOr(3.0), 3.0);
  EXPECT_DOUBLE_EQ(root["objects"][0]["position"][1].Number(), 2.0);
  const std::string f = path.string();
  EXPECT_EQ(ErrorOf([&] { root["objects"][0]["position"][2].Number(); }),
            f + ": objects[0].position[2]: expected a number, got string");
  EXPECT_EQ(ErrorOf([&] { root["objects"][0]["size"].Number(); }), f + ": objects[0].size: missing");
  EXPECT_EQ(ErrorOf([&] { root["objects"][1].Number(); }), f + ": objects[1]: missing (array has 1 elements)");
  EXPECT_EQ(ErrorOf([&] { root["resolution"].Integer(); }), f + ": resolution: expected an integer, got 0.05");
  EXPECT_EQ(ErrorOf([&] { root.CheckKeys({"resolution", "name", "objects"}); }), f + ": on: unknown key");
  EXPECT_EQ(root["objects"].Elements().size(), 1u);
}

TEST(Json, SyntaxErrorsHaveTheirLine) {
  semnav::testing::TemporaryDirectory dir;
  const auto path = dir.path() / "bad.json";
  std::ofstream(path) << "{\n  \"a\": 1,\n  \"b\": ]\n}\n";
  const auto result = ReadJsonFile(path);
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.error().ToString().rfind(path.string() + ":3: JSON syntax error: ", 0), 0u)
      << result.error().ToString();
  const auto missing = ReadJsonFile(dir.path() / "none.json");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().ToString(),
            (dir.path() / "none.json").string() + ": cannot open: No such file or directory");
}

TEST(Json, WritesAtomicallyAndReadsBack) {
  semnav::testing::TemporaryDirectory dir;
  nlohmann::ordered_json j;
  j["z"] = 1;
  j["a"] = {1.5, 2.5};
  ASSERT_TRUE(WriteJsonFile(dir.path() / "sub/out.json", j).ok());
  EXPECT_EQ(ReadFile(dir.path() / "sub/out.json").value(), "{\n  \"z\": 1,\n  \"a\": [\n    1.5,\n    2.5\n  ]\n}\n");
  EXPECT_DOUBLE_EQ(ReadJsonFile(dir.path() / "sub/out.json").value().root()["a"][1].Number(), 2.5);
  // Only the final file is left in the folder (no temporary).
  EXPECT_EQ(
      std::distance(std::filesystem::directory_iterator(dir.path() / "sub"), std::filesystem::directory_iterator()), 1);
}

}  // namespace
}  // namespace semnav::io
