// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// Whole suite runs: the results folder, determinism, and protection of an earlier run.
#include "loopbench/runner/suite_runner.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "loopbench/common/error.h"
#include "loopbench/metrics/results_io.h"

namespace loopbench::runner {
namespace {

std::string ReadFile(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

class SuiteRunTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("loopbench_suite_run_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
    std::ofstream(dir_ / "suite.yaml")
        << "name: two_routes\ntown: town01_grid\nseed: 5\nbackground_vehicles: 20\nroutes:\n"
           "  - id: east\n    keypoints: [[20, 197], [380, 197]]\n"
           "  - id: left\n    keypoints: [[30, 197], [203, 370]]\n";
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  RunOptions Options(const std::string& out) const {
    RunOptions options;
    options.suite = (dir_ / "suite.yaml").string();
    options.agent = "expert";
    options.out_dir = dir_ / out;
    return options;
  }

  std::filesystem::path dir_;
};

TEST_F(SuiteRunTest, WritesBench2DriveFilesAndTheSameBytesTwice) {
  const RunSummary first = RunSuite(Options("a"));
  const RunSummary second = RunSuite(Options("b"));
  ASSERT_EQ(first.records.size(), 2u);
  EXPECT_EQ(first.summary.route_count, 2);

  // The files read back as Bench2Drive results, with the same scores.
  const auto merged = metrics::ReadRecords(dir_ / "a" / "merged.json");
  ASSERT_EQ(merged.size(), 2u);
  const auto checkpoint = metrics::ReadRecords(dir_ / "a" / "checkpoint.json");
  ASSERT_EQ(checkpoint.size(), 2u);
  EXPECT_EQ(checkpoint[0].score_composed, first.records[0].score_composed);
  EXPECT_TRUE(std::filesystem::exists(dir_ / "a" / "routes" / "east.json"));

  // Same binary, suite and agent: identical files (wall time lives apart, in timings.json).
  for (const char* file : {"merged.json", "checkpoint.json", "leaderboard.md", "routes/east.json",
                           "routes/left.json"}) {
    EXPECT_EQ(ReadFile(dir_ / "a" / file), ReadFile(dir_ / "b" / file)) << file;
  }
  EXPECT_TRUE(std::filesystem::exists(dir_ / "a" / "timings.json"));
}

TEST_F(SuiteRunTest, RefusesToOverwriteAnEarlierRunUnlessAsked) {
  RunSuite(Options("a"));
  const std::string before = ReadFile(dir_ / "a" / "checkpoint.json");
  EXPECT_THROW(RunSuite(Options("a")), InputError);
  EXPECT_EQ(ReadFile(dir_ / "a" / "checkpoint.json"), before);  // nothing lost
  RunOptions overwrite = Options("a");
  overwrite.overwrite = true;
  EXPECT_NO_THROW(RunSuite(overwrite));
}

}  // namespace
}  // namespace loopbench::runner
