// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// A shared-library planner that segfaults, aborts or hangs inside its step costs that route
// ("Failed - Agent crashed", with the signal and the tick) and nothing else.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "loopbench/runner/suite_runner.h"

namespace loopbench::runner {
namespace {

namespace fs = std::filesystem;

// ASan turns a segfault into its report and exit code 1 instead of the signal.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSignalsReachTheParent = false;
#else
constexpr bool kSignalsReachTheParent = true;
#endif

constexpr const char* kSuite =
    "name: two_straight\ntown: town01_grid\nseed: 3\nbackground_vehicles: 0\nroutes:\n"
    "  - id: south\n    keypoints: [[20, -3], [70, -3]]\n"
    "  - id: north\n    keypoints: [[20, 197], [70, 197]]\n";

class AgentCrashTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    root_ = fs::temp_directory_path() /
            ("loopbench_agent_crash_" + std::string(info->name()) + std::to_string(getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
    std::ofstream(root_ / "suite.yaml") << kSuite;
  }
  void TearDown() override {
    unsetenv("LOOPBENCH_AGENT_STEP_TIMEOUT");
    fs::remove_all(root_);
  }

  /// Runs the suite with the crash plugin doing `mode` at tick 30 on the south route.
  RunSummary Run(const std::string& mode) {
    RunOptions options;
    options.suite = (root_ / "suite.yaml").string();
    options.agent = std::string(CRASH_PLUGIN) + ":" + mode + " 30 100";
    options.out_dir = root_ / "out";
    options.workers = 1;
    return RunSuite(options, [this](const std::string& line) { lines_.push_back(line); });
  }

  bool Said(const std::string& text) const {
    for (const std::string& line : lines_) {
      if (line.find(text) != std::string::npos) return true;
    }
    return false;
  }

  /// The north route ran as if nothing had happened.
  static void ExpectNorthNormal(const RunSummary& run) {
    ASSERT_EQ(run.records.size(), 2u);
    EXPECT_EQ(run.records[1].route_id, "RouteScenario_north_rep0");
    EXPECT_EQ(run.records[1].status, "Completed");
    EXPECT_EQ(run.records[1].score_route, 100.0);
  }

  fs::path root_;
  std::vector<std::string> lines_;
};

TEST_F(AgentCrashTest, ASegfaultInTheStepIsAnAgentCrashAndTheNextRouteRuns) {
  const RunSummary run = Run("segv");
  ASSERT_EQ(run.records.size(), 2u);
  EXPECT_EQ(run.records[0].status, "Failed - Agent crashed");
  EXPECT_EQ(run.records[0].score_composed, 0.0);
  EXPECT_TRUE(Said("in its step at tick 30")) << ::testing::PrintToString(lines_);
  if (kSignalsReachTheParent) {
    EXPECT_TRUE(Said("SIGSEGV")) << ::testing::PrintToString(lines_);
  }
  ExpectNorthNormal(run);
}

TEST_F(AgentCrashTest, AnAbortInTheStepIsAnAgentCrash) {
  const RunSummary run = Run("abort");
  ASSERT_EQ(run.records.size(), 2u);
  EXPECT_EQ(run.records[0].status, "Failed - Agent crashed");
  EXPECT_TRUE(Said("in its step at tick 30")) << ::testing::PrintToString(lines_);
  EXPECT_TRUE(Said("SIGABRT")) << ::testing::PrintToString(lines_);
  ExpectNorthNormal(run);
}

// LOOPBENCH_AGENT_STEP_TIMEOUT = 0.2 s: the worker is killed once the step has run 1.2 s.
TEST_F(AgentCrashTest, AHungStepIsAnAgentCrashAtTheStepLimit) {
  setenv("LOOPBENCH_AGENT_STEP_TIMEOUT", "0.2", 1);
  const RunSummary run = Run("hang");
  ASSERT_EQ(run.records.size(), 2u);
  EXPECT_EQ(run.records[0].status, "Failed - Agent crashed");
  EXPECT_TRUE(Said("step at tick 30 exceeded its limit")) << ::testing::PrintToString(lines_);
  ExpectNorthNormal(run);
}

}  // namespace
}  // namespace loopbench::runner
