#include "semnav/io/log_info.h"

#include <gtest/gtest.h>

#include <fmt/format.h>

#include <fstream>

#include "semnav/core/testing/shared_data.h"

namespace semnav::io {
namespace {

// One row of the table in ../shared/datasets/laser/README.md.
struct ReadmeRow {
  const char* file;
  std::vector<std::pair<std::string, std::int64_t>> counts;  // in the README's order
  std::size_t beams;
  const char* time_span;  // as printed there
  const char* path_m;
};

const std::vector<ReadmeRow>& ReadmeTable() {
  static const std::vector<ReadmeRow> rows = {
      {"intel/intel.clf.gz", {{"ODOM", 26915}, {"FLASER", 13631}, {"PARAM", 1}}, 180, "2691.3", "508"},
      {"aces/aces.clf.gz", {{"ODOM", 7375}, {"FLASER", 7374}, {"PARAM", 1}}, 180, "1365.7", "325"},
      {"mit-csail/mit-csail.clf.gz", {{"FLASER", 1988}}, 361, "424.0", "374"},
      {"mit-killian/mit-killian.synthetic-time.clf.gz", {{"FLASER", 17480}, {"PARAM", 1}}, 180, "1747.9", "1911"},
      {"freiburg-campus/freiburg-campus-corrected.log.gz",
       {{"ODOM", 17691}, {"FLASER", 2008}, {"NEFF", 2008}, {"PARAM", 245}},
       360,
       "1502.9",
       "1754"},
  };
  return rows;
}

void ExpectMatchesReadme(const LogInfo& info, const ReadmeRow& row) {
  EXPECT_EQ(info.SortedCounts(), row.counts) << row.file;
  ASSERT_EQ(info.beams_per_scan.size(), 1u) << row.file;
  EXPECT_EQ(info.beams_per_scan.begin()->first, row.beams) << row.file;
  EXPECT_EQ(fmt::format("{:.1f}", info.time_span()), row.time_span) << row.file;
  EXPECT_EQ(fmt::format("{:.0f}", info.laser_odometry_path_m), row.path_m) << row.file;
  const std::string text = FormatLogInfo(info);
  EXPECT_NE(text.find(fmt::format("time span: {} s", row.time_span)), std::string::npos) << text;
  EXPECT_NE(text.find(fmt::format("odometry path: {} m", row.path_m)), std::string::npos) << text;
  EXPECT_NE(text.find(fmt::format("beams per scan: {}\n", row.beams)), std::string::npos) << text;
}

TEST(LogInfo, ReproducesTheSharedReadmeTable) {
  SEMNAV_REQUIRE_SHARED_DATA(shared);
  for (const ReadmeRow& row : ReadmeTable()) {
#ifdef SEMNAV_SANITIZED
    // The sanitizer build reads the two smallest logs only (ASan is 10-20x slower).
    if (std::string(row.file).find("mit-csail") == std::string::npos &&
        std::string(row.file).find("freiburg") == std::string::npos) {
      continue;
    }
#endif
    SCOPED_TRACE(row.file);
    const LogInfo info = ComputeLogInfo(shared / "datasets/laser" / row.file);
    ExpectMatchesReadme(info, row);
    EXPECT_EQ(info.unknown_lines, row.counts.size() == 4 ? 2008 : 0);  // NEFF only
  }
}

TEST(LogInfo, IntelTimestampsGoBackwardsAsTheReadmeSays) {
  SEMNAV_REQUIRE_SHARED_DATA(shared);
#ifdef SEMNAV_SANITIZED
  GTEST_SKIP() << "whole intel log: release build only";
#endif
  const LogInfo info = ComputeLogInfo(shared / "datasets/laser/intel/intel.clf.gz");
  EXPECT_EQ(info.laser_time_backward_steps, 631);
  EXPECT_EQ(info.odom_time_backward_steps, 602);
  EXPECT_FLOAT_EQ(info.flaser_range_max, 81.83f);  // README: 81.83 = no return
  EXPECT_GT(info.no_return_readings, 0);
}

TEST(LogInfoCommand, PrintsTheReadmeFiguresEndToEnd) {
  SEMNAV_REQUIRE_SHARED_DATA(shared);
  const auto& row = ReadmeTable()[2];  // mit-csail: the smallest log, no ODOM lines
  const auto result = semnav::testing::RunCommand(
      fmt::format("'{}' log-info '{}'", semnav::testing::CliPath().string(),
                  (shared / "datasets/laser" / row.file).string()));
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("lines: FLASER 1988\n"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("beams per scan: 361\n"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("time span: 424.0 s"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("odometry path: 374 m"), std::string::npos) << result.output;
}

TEST(LogInfoCommand, BadLogExitsWithTwoAndOneLine) {
  semnav::testing::TemporaryDirectory dir;
  const auto path = dir.path() / "bad.clf";
  std::ofstream(path) << "FLASER 3 1.0 2.0\n";
  const auto result = semnav::testing::RunCommand(
      fmt::format("'{}' log-info '{}'", semnav::testing::CliPath().string(), path.string()));
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_EQ(result.output, "semnav: " + path.string() + ":1: FLASER: truncated line: 4 of 14 fields (3 beams)\n");
  const auto usage = semnav::testing::RunCommand(fmt::format("'{}' log-info", semnav::testing::CliPath().string()));
  EXPECT_EQ(usage.exit_code, 1);
}

}  // namespace
}  // namespace semnav::io
