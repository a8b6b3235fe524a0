#include "semnav/core/coco_classes.h"

#include <gtest/gtest.h>

namespace semnav {
namespace {

TEST(CocoClasses, ContiguousIdsOfTheOfficialNames) {
  ASSERT_EQ(CocoClassNames().size(), 80u);
  EXPECT_EQ(CocoClassNames()[0], "person");
  EXPECT_EQ(CocoClassNames()[62], "tv");
  EXPECT_EQ(CocoClassNames()[79], "toothbrush");
  for (std::size_t id = 0; id < CocoClassNames().size(); ++id) {
    EXPECT_EQ(OfficialCocoClassId(CocoClassNames()[id]), static_cast<int>(id));
  }
}

TEST(CocoClasses, OldSpellingsMapToTheOfficialName) {
  EXPECT_EQ(CanonicalClassName("tvmonitor"), "tv");
  EXPECT_EQ(CanonicalClassName(" sofa\r"), "couch");
  EXPECT_EQ(CanonicalClassName("diningtable"), "dining table");
  EXPECT_EQ(CanonicalClassName("unicorn"), "unicorn");
  EXPECT_EQ(CocoClassId("pottedplant"), 58);
  EXPECT_EQ(CocoClassId("aeroplane"), 4);
  EXPECT_EQ(CocoClassId("unicorn"), std::nullopt);
}

TEST(CocoClasses, OfficialIdRejectsOldSpellings) {
  EXPECT_EQ(OfficialCocoClassId("tv"), 62);
  EXPECT_EQ(OfficialCocoClassId("tvmonitor"), std::nullopt);
  EXPECT_EQ(OfficialCocoClassId("sofa"), std::nullopt);
}

}  // namespace
}  // namespace semnav
