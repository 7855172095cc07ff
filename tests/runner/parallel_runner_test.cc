// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// Suite runs in worker processes: crashes cost one route, a killed run resumes to the same
// bytes, worker counts and shards do not change the files, bad input stops with a message.
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include <gtest/gtest.h>

#include "loopbench/agents/planner.h"
#include "loopbench/common/error.h"
#include "loopbench/metrics/results_io.h"
#include "loopbench/runner/suite_runner.h"

namespace loopbench::runner {
namespace {

namespace fs = std::filesystem;

std::string ReadFile(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// Every file of a results folder but timings.json (wall time), by relative path.
std::map<std::string, std::string> ResultFiles(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (!entry.is_regular_file()) continue;
    const std::string name = fs::relative(entry.path(), dir).string();
    if (name != "timings.json") files[name] = ReadFile(entry.path());
  }
  return files;
}

/// Lists what differs between two folders, for a readable failure.
std::string Differences(const std::map<std::string, std::string>& a,
                        const std::map<std::string, std::string>& b) {
  std::string text;
  for (const auto& [name, content] : a) {
    const auto found = b.find(name);
    if (found == b.end()) {
      text += name + " missing; ";
    } else if (found->second != content) {
      text += name + " differs; ";
    }
  }
  for (const auto& [name, content] : b) {
    if (!a.count(name)) text += name + " extra; ";
  }
  return text;
}

/// The expert, with a hook on every step.
class HookedExpert final : public agents::Planner {
 public:
  explicit HookedExpert(std::function<void(int)> hook)
      : expert_(agents::MakePlanner("expert")), hook_(std::move(hook)) {}
  void Reset(std::uint64_t seed) override {
    steps_ = 0;
    expert_->Reset(seed);
  }
  VehicleControl Step(const agents::Observation& observation) override {
    hook_(++steps_);
    return expert_->Step(observation);
  }
  bool privileged() const override { return expert_->privileged(); }

 private:
  std::unique_ptr<agents::Planner> expert_;
  std::function<void(int)> hook_;
  int steps_{0};
};

constexpr const char* kSuite =
    "name: three_short\ntown: town01_grid\nseed: 7\nbackground_vehicles: 8\nroutes:\n"
    "  - id: east\n    keypoints: [[20, 197], [180, 197]]\n"
    "  - id: left\n    keypoints: [[30, 197], [203, 370]]\n"
    "  - id: south_east\n    keypoints: [[20, -3], [160, -3]]\n";

class ParallelRunTest : public ::testing::Test {
 protected:
  /// Per process: ctest runs each test in its own process, several at once.
  static fs::path Root() {
    static const fs::path root =
        fs::temp_directory_path() / ("loopbench_parallel_run_" + std::to_string(getpid()));
    return root;
  }

  /// One uninterrupted two-worker run, shared as the reference.
  static void SetUpTestSuite() {
    fs::remove_all(Root());
    fs::create_directories(Root());
    std::ofstream(Root() / "suite.yaml") << kSuite;
    RunOptions options = Options("reference");
    options.workers = 2;
    RunSuite(options);
  }
  static void TearDownTestSuite() { fs::remove_all(Root()); }

  static RunOptions Options(const std::string& out) {
    RunOptions options;
    options.suite = (Root() / "suite.yaml").string();
    options.agent = "expert";
    options.out_dir = Root() / out;
    return options;
  }
  static fs::path Dir(const std::string& out) { return Root() / out; }
};

TEST_F(ParallelRunTest, OneAndTwoWorkersWriteIdenticalFilesInSuiteOrder) {
  RunOptions options = Options("one_worker");
  options.workers = 1;
  const RunSummary run = RunSuite(options);
  EXPECT_EQ(Differences(ResultFiles(Dir("reference")), ResultFiles(Dir("one_worker"))), "");
  const auto files = ResultFiles(Dir("reference"));
  for (const char* name : {"checkpoint.json", "merged.json", "leaderboard.md", "manifest.json",
                           "routes/east.json", "routes/left.json", "routes/south_east.json",
                           "merged_ability.json", "merged_efficiency_comfort.json"}) {
    EXPECT_TRUE(files.count(name)) << name;
  }

  // Records in suite order whatever order the workers finished in.
  const auto records = metrics::ReadRecords(Dir("reference") / "checkpoint.json");
  ASSERT_EQ(records.size(), 3u);
  EXPECT_EQ(records[0].route_id, "RouteScenario_east_rep0");
  EXPECT_EQ(records[1].route_id, "RouteScenario_left_rep0");
  EXPECT_EQ(records[2].route_id, "RouteScenario_south_east_rep0");
  for (const auto& record : records) EXPECT_EQ(record.score_composed, 100.0) << record.route_id;
  EXPECT_EQ(run.summary.driving_score, 100.0);
  // The manifest names what decides the results.
  const std::string manifest = ReadFile(Dir("reference") / "manifest.json");
  for (const char* key : {"\"git_commit\"", "\"suite_hash\"", "\"agent\": \"expert\"", "\"seed\"",
                          "\"machine\"", "\"cores\""}) {
    EXPECT_NE(manifest.find(key), std::string::npos) << key;
  }
}

TEST_F(ParallelRunTest, AWorkerKilledMidRouteCostsOnlyThatRoute) {
  RunOptions options = Options("killed_worker");
  options.workers = 2;
  options.make_planner = [](const std::string& route_id) -> std::unique_ptr<agents::Planner> {
    if (route_id != "RouteScenario_left_rep0") return agents::MakePlanner("expert");
    return std::make_unique<HookedExpert>([](int step) {
      if (step == 40) raise(SIGKILL);
    });
  };
  std::vector<std::string> lines;
  const RunSummary run = RunSuite(options, [&](const std::string& line) { lines.push_back(line); });

  ASSERT_EQ(run.records.size(), 3u);
  // Killed while the planner was stepping: the planner's fault.
  EXPECT_EQ(run.records[1].status, "Failed - Agent crashed");
  EXPECT_EQ(run.records[1].score_composed, 0.0);
  EXPECT_EQ(run.records[0].score_composed, 100.0);
  EXPECT_EQ(run.records[2].score_composed, 100.0);
  // The reason names the signal; the route's own file says it failed.
  bool reason_seen = false;
  for (const auto& line : lines) reason_seen |= line.find("SIGKILL") != std::string::npos;
  EXPECT_TRUE(reason_seen);
  const auto checkpoint = metrics::ReadRecords(Dir("killed_worker") / "checkpoint.json");
  ASSERT_EQ(checkpoint.size(), 3u);
  EXPECT_EQ(checkpoint[1].status, "Failed - Agent crashed");
  EXPECT_NE(ReadFile(Dir("killed_worker") / "routes" / "left.json").find("Agent crashed"),
            std::string::npos);
  // The other routes are the reference's, byte for byte.
  EXPECT_EQ(ReadFile(Dir("killed_worker") / "routes" / "east.json"),
            ReadFile(Dir("reference") / "routes" / "east.json"));
}

// Killed outside the planner (here while the worker sets the route up): the harness's fault.
TEST_F(ParallelRunTest, AWorkerKilledOutsideThePlannerIsASimulationCrash) {
  RunOptions options = Options("killed_outside");
  options.workers = 2;
  options.make_planner = [](const std::string& route_id) -> std::unique_ptr<agents::Planner> {
    if (route_id == "RouteScenario_left_rep0") raise(SIGKILL);
    return agents::MakePlanner("expert");
  };
  const RunSummary run = RunSuite(options);
  ASSERT_EQ(run.records.size(), 3u);
  EXPECT_EQ(run.records[1].status, "Failed - Simulation crashed");
  EXPECT_EQ(run.records[0].score_composed, 100.0);
  EXPECT_EQ(run.records[2].score_composed, 100.0);
}

TEST_F(ParallelRunTest, AStuckRouteEndsAtItsWallClockLimit) {
  RunOptions options = Options("stuck");
  options.workers = 2;
  options.route_timeout_s = 0.5;
  options.make_planner = [](const std::string& route_id) -> std::unique_ptr<agents::Planner> {
    if (route_id != "RouteScenario_east_rep0") return agents::MakePlanner("expert");
    return std::make_unique<HookedExpert>([](int step) {
      while (step == 10) pause();  // hangs, as a deadlocked planner would
    });
  };
  const RunSummary run = RunSuite(options);
  ASSERT_EQ(run.records.size(), 3u);
  EXPECT_EQ(run.records[0].status, "Failed - TickRuntime");
  EXPECT_EQ(run.records[1].score_composed, 100.0);
}

TEST_F(ParallelRunTest, ARunKilledMidwayResumesToTheFilesOfAnUninterruptedRun) {
  const fs::path dir = Dir("killed_run");
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    // The run to be killed: slowed down so that the kill lands mid-way.
    RunOptions options = Options("killed_run");
    options.workers = 1;
    options.make_planner = [](const std::string&) -> std::unique_ptr<agents::Planner> {
      return std::make_unique<HookedExpert>(
          [](int) { std::this_thread::sleep_for(std::chrono::milliseconds(2)); });
    };
    try {
      RunSuite(options);
    } catch (...) {
    }
    _exit(0);
  }
  int status = 0;
  while (!fs::exists(dir / "checkpoint.json")) {
    ASSERT_EQ(waitpid(child, &status, WNOHANG), 0) << "the run ended before its first route";
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  kill(child, SIGKILL);
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  const auto partial = metrics::ReadRecords(dir / "checkpoint.json");
  ASSERT_GE(partial.size(), 1u);
  ASSERT_LT(partial.size(), 3u) << "the run finished before the kill";
  EXPECT_FALSE(fs::exists(dir / "merged.json"));

  // Without --resume the folder is refused; with it the run finishes.
  EXPECT_THROW(RunSuite(Options("killed_run")), InputError);
  RunOptions resume = Options("killed_run");
  resume.resume = true;
  RunSuite(resume);
  EXPECT_EQ(Differences(ResultFiles(Dir("reference")), ResultFiles(dir)), "");
  EXPECT_TRUE(fs::exists(dir / "timings.json"));
  EXPECT_FALSE(fs::exists(dir / ".work"));
}

TEST_F(ParallelRunTest, ShardsMergeIntoTheFilesOfAFullRun) {
  for (int k = 1; k <= 2; ++k) {
    RunOptions options = Options("shard" + std::to_string(k));
    options.shard_index = k;
    options.shard_count = 2;
    const RunSummary shard = RunSuite(options);
    EXPECT_EQ(shard.records.size(), k == 1 ? 2u : 1u);  // split_xml's contiguous chunks
  }
  MergeOptions merge;
  merge.shard_dirs = {Dir("shard2"), Dir("shard1")};  // any order
  merge.out_dir = Dir("merged");
  MergeShards(merge);
  EXPECT_EQ(Differences(ResultFiles(Dir("reference")), ResultFiles(Dir("merged"))), "");

  // A missing or repeated shard is refused, and nothing is written.
  merge.out_dir = Dir("merged_bad");
  merge.shard_dirs = {Dir("shard1")};
  EXPECT_THROW(MergeShards(merge), InputError);
  merge.shard_dirs = {Dir("shard1"), Dir("shard1")};
  EXPECT_THROW(MergeShards(merge), InputError);
  EXPECT_FALSE(fs::exists(Dir("merged_bad") / "checkpoint.json"));
}

TEST_F(ParallelRunTest, RepetitionsUseTheirOwnSeedsAndReportMeanAndSpread) {
  std::ofstream(Root() / "one.yaml")
      << "name: one\ntown: town01_grid\nseed: 3\nbackground_vehicles: 8\nroutes:\n"
         "  - id: east\n    keypoints: [[20, 197], [120, 197]]\n";
  RunOptions options = Options("repeated");
  options.suite = (Root() / "one.yaml").string();
  options.repetitions = 3;
  const RunSummary run = RunSuite(options);
  ASSERT_EQ(run.records.size(), 3u);
  EXPECT_EQ(run.records[2].route_id, "RouteScenario_east_rep2");
  EXPECT_EQ(run.records[2].index, 2);
  EXPECT_TRUE(fs::exists(Dir("repeated") / "routes" / "east_rep1.json"));
  const std::string manifest = ReadFile(Dir("repeated") / "manifest.json");
  std::vector<std::string> seeds;
  for (std::size_t at = manifest.find("\"seed\": "); at != std::string::npos;
       at = manifest.find("\"seed\": ", at + 1)) {
    seeds.push_back(manifest.substr(at, manifest.find('}', at) - at));
  }
  ASSERT_EQ(seeds.size(), 3u);
  EXPECT_NE(seeds[0], seeds[1]);
  EXPECT_NE(seeds[1], seeds[2]);
  const std::string repetitions = ReadFile(Dir("repeated") / "repetitions.json");
  EXPECT_NE(repetitions.find("\"driving_score_mean\""), std::string::npos);
  EXPECT_NE(repetitions.find("\"driving_score_std\""), std::string::npos);
  EXPECT_NE(run.table_markdown.find("3 repetitions"), std::string::npos);
}

TEST_F(ParallelRunTest, BadInputStopsWithAMessageAndLosesNothing) {
  RunOptions unknown_suite = Options("bad");
  unknown_suite.suite = "no_such_suite";
  EXPECT_THROW(RunSuite(unknown_suite), InputError);
  RunOptions unknown_agent = Options("bad");
  unknown_agent.agent = "no_such_agent";
  EXPECT_THROW(RunSuite(unknown_agent), InputError);
  EXPECT_FALSE(fs::exists(Dir("bad")));

  // A folder holding another run is left as it was.
  const auto before = ResultFiles(Dir("reference"));
  EXPECT_THROW(RunSuite(Options("reference")), InputError);
  EXPECT_EQ(ResultFiles(Dir("reference")), before);

  // Resuming against a changed suite is refused unless forced.
  fs::copy(Dir("reference"), Dir("changed"), fs::copy_options::recursive);
  std::ofstream(Root() / "changed.yaml") << std::string(kSuite) +
                                                "  - id: extra\n"
                                                "    keypoints: [[20, 197], "
                                                "[100, 197]]\n";
  RunOptions changed = Options("changed");
  changed.suite = (Root() / "changed.yaml").string();
  changed.resume = true;
  try {
    RunSuite(changed);
    ADD_FAILURE() << "resumed a run of another suite";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("--force"), std::string::npos) << error.what();
  }
  EXPECT_EQ(ResultFiles(Dir("changed")), before);
  RunOptions no_run = Options("nothing_here");
  no_run.resume = true;
  EXPECT_THROW(RunSuite(no_run), InputError);
}

TEST_F(ParallelRunTest, AFullDiskStopsTheRunAndKeepsTheRoutesDone) {
  // The second route's file cannot be written, as on a full disk (/dev/full refuses writes).
  const fs::path dir = Dir("full");
  fs::create_directories(dir / "routes");
  fs::create_symlink("/dev/full", dir / "routes" / "left.json.tmp");
  RunOptions options = Options("full");
  options.workers = 1;
  try {
    RunSuite(options);
    ADD_FAILURE() << "wrote to a full disk";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("disk full"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("--resume"), std::string::npos) << error.what();
  }
  const auto kept = metrics::ReadRecords(dir / "checkpoint.json");
  ASSERT_EQ(kept.size(), 1u);
  EXPECT_EQ(kept[0].route_id, "RouteScenario_east_rep0");

  // Space freed: the resumed run ends where an uninterrupted one does.
  fs::remove(dir / "routes" / "left.json.tmp");
  options.resume = true;
  RunSuite(options);
  EXPECT_EQ(Differences(ResultFiles(Dir("reference")), ResultFiles(dir)), "");
}

}  // namespace
}  // namespace loopbench::runner
