#include "semnav/core/atomic_file.h"

#include <gtest/gtest.h>

#include "semnav/core/testing/shared_data.h"

namespace semnav {
namespace {

TEST(AtomicFile, WritesAndLeavesNoTemporary) {
  testing::TemporaryDirectory dir;
  const auto path = dir.path() / "sub" / "out.txt";
  ASSERT_TRUE(WriteFileAtomically(path, "hello\n").ok());
  EXPECT_EQ(ReadFile(path).value(), "hello\n");
  int entries = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(path.parent_path())) ++entries;
  EXPECT_EQ(entries, 1);
}

TEST(AtomicFile, FailedWriterLeavesOldFileUntouched) {
  testing::TemporaryDirectory dir;
  const auto path = dir.path() / "map.pgm";
  ASSERT_TRUE(WriteFileAtomically(path, "old").ok());
  const Status status = WriteFileAtomically(path, [](const std::filesystem::path& tmp) -> Status {
    EXPECT_EQ(tmp.extension(), ".pgm");
    (void)WriteFileAtomically(tmp, "partial");
    return MakeError(ErrorCode::kIoError, "simulated failure");
  });
  EXPECT_FALSE(status.ok());
  EXPECT_EQ(ReadFile(path).value(), "old");
  int entries = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir.path())) ++entries;
  EXPECT_EQ(entries, 1);
}

TEST(AtomicFile, ReadMissingFileNamesIt) {
  const auto result = ReadFile("/nonexistent/semnav.yaml");
  ASSERT_FALSE(result.ok());
  EXPECT_NE(result.error().ToString().find("/nonexistent/semnav.yaml"), std::string::npos);
}

TEST(Error, OneLineFormat) {
  const Error e =
      MakeError(ErrorCode::kParseError, "must be > 0").WithFile("map.yaml").WithLine(3).WithField("resolution");
  EXPECT_EQ(e.ToString(), "map.yaml:3: resolution: must be > 0");
}

}  // namespace
}  // namespace semnav
