#include "semnav/objects/objects_json.h"

#include <gtest/gtest.h>

#include "semnav/core/testing/shared_data.h"

namespace semnav::objects {
namespace {

TEST(ObjectsJson, RoundTripKeepsEveryField) {
  ObjectMapFile file;
  file.objects.push_back({"chair_0", "chair", {1.5, -2.25, 0.45}, {0.5, 0.6, 0.9}, 0.3, 0.97, 12});
  file.objects.push_back({"dining_table_4", "dining table", {0.0, 3.0, 0.375}, {1.4, 0.8, 0.75}, -1.2, 0.5, 3});
  testing::TemporaryDirectory dir;
  ASSERT_TRUE(WriteObjectsJson(dir.path() / "objects.json", file).ok());
  const auto read = ReadObjectsJson(dir.path() / "objects.json");
  ASSERT_TRUE(read.ok()) << read.error().ToString();
  ASSERT_EQ(read->objects.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    const MappedObject& a = file.objects[i];
    const MappedObject& b = read->objects[i];
    EXPECT_EQ(a.id, b.id);
    EXPECT_EQ(a.class_name, b.class_name);
    EXPECT_EQ(a.position, b.position);
    EXPECT_EQ(a.size, b.size);
    EXPECT_EQ(a.yaw, b.yaw);
    EXPECT_EQ(a.confidence, b.confidence);
    EXPECT_EQ(a.observations, b.observations);
  }
  EXPECT_EQ(read->frame, "map");
}

TEST(ObjectsJson, GroundTruthWithoutConfidenceIsAccepted) {
  const auto read = ParseObjectsJson(
      R"({"schema_version":1,"frame":"map","objects":[{"id":"c1","class":"chair","position":[1,2,0.4],"size":[0.5,0.5,0.9],"yaw":0}]})",
      "gt.json");
  ASSERT_TRUE(read.ok()) << read.error().ToString();
  EXPECT_EQ(read->objects[0].observations, 0);
  EXPECT_EQ(read->objects[0].confidence, 1.0);
}

struct Corruption {
  const char* text;
  const char* field;
};

TEST(ObjectsJson, CorruptedFilesGiveFieldLevelErrors) {
  const Corruption cases[] = {
      {R"({"schema_version":1,"objects":[{"id":"a","class":"chair","position":[1,2]}]})", "objects[0].position"},
      {R"({"schema_version":1,"objects":[{"id":"a","class":"chair","position":[1,"x",3]}]})", "objects[0].position[1]"},
      {R"({"schema_version":1,"objects":[{"id":"a","position":[1,2,3]}]})", "objects[0].class"},
      {R"({"schema_version":1,"objects":[{"id":"a","class":"c","position":[1,2,3],"colour":1}]})", "objects[0].colour"},
      {R"({"schema_version":1,"objects":[{"id":"a","class":"c","position":[1,2,3],"confidence":1.5}]})",
       "objects[0].confidence"},
      {R"({"schema_version":1,"objects":[{"id":"a","class":"c","position":[0,0,0]},{"id":"a","class":"c","position":[0,0,0]}]})",
       "objects[1].id"},
      {R"({"schema_version":2,"objects":[]})", "schema_version"},
      {R"({"objects":[]})", "schema_version"},
      {R"({"schema_version":1,"objects":{}})", "objects"},
  };
  for (const Corruption& c : cases) {
    const auto read = ParseObjectsJson(c.text, "objects.json");
    ASSERT_FALSE(read.ok()) << c.text;
    EXPECT_EQ(read.error().field, c.field) << c.text;
    EXPECT_EQ(read.error().file, "objects.json");
    EXPECT_NE(read.error().ToString().find(c.field), std::string::npos);
  }
}

TEST(ObjectsJson, SyntaxErrorNamesTheLine) {
  const auto read = ParseObjectsJson("{\n\"schema_version\": 1,\n\"objects\": [\n  {oops}\n]}\n", "objects.json");
  ASSERT_FALSE(read.ok());
  EXPECT_EQ(read.error().line, 4);
}

}  // namespace
}  // namespace semnav::objects
