#include "semnav/io/numeric_table.h"

#include <gtest/gtest.h>

#include "semnav/core/atomic_file.h"
#include "semnav/core/testing/shared_data.h"

namespace semnav::io {
namespace {

TEST(NumericTable, SkipsCommentsAndBlankLinesAndKeepsLineNumbers) {
  testing::TemporaryDirectory dir;
  const auto path = dir.path() / "table.txt";
  ASSERT_TRUE(
      WriteFileAtomically(path, "# a b c\n\n1 2 3\n  \t\r\n-4.5 5e-1 6 trailing words\n   # indented comment\n7 8 9\n")
          .ok());
  auto rows = ReadNumericTable(path, 3, "a b c");
  ASSERT_TRUE(rows.ok()) << rows.error().ToString();
  ASSERT_EQ(rows->size(), 3u);
  EXPECT_EQ((*rows)[0].line, 3);
  EXPECT_EQ((*rows)[1].line, 5);
  EXPECT_EQ((*rows)[1].values, (std::vector<double>{-4.5, 0.5, 6.0}));
  EXPECT_EQ((*rows)[2].line, 7);
}

TEST(NumericTable, ShortNonNumericOrNonFiniteRowsNameFileAndLine) {
  testing::TemporaryDirectory dir;
  for (const char* bad : {"1 2\n", "1 x 3\n", "1 nan 3\n", "1 2 inf\n"}) {
    const auto path = dir.path() / "bad.txt";
    ASSERT_TRUE(WriteFileAtomically(path, std::string("# header\n1 2 3\n") + bad).ok());
    auto rows = ReadNumericTable(path, 3, "a b c");
    ASSERT_FALSE(rows.ok()) << bad;
    EXPECT_EQ(rows.error().line, 3) << bad;
    EXPECT_NE(rows.error().file.find("bad.txt"), std::string::npos);
    EXPECT_NE(rows.error().message.find("expected 3 numbers: a b c"), std::string::npos) << rows.error().message;
  }
  EXPECT_FALSE(ReadNumericTable(dir.path() / "missing.txt", 3, "a b c").ok());
}

}  // namespace
}  // namespace semnav::io
