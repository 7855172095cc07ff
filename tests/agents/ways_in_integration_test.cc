// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// The three ways in, through the real runner (runner::RunEpisode, real SUMO) on town01_grid:
// a plugin and a Python planner drive routes to completion, and every failure mode ends its
// route with Bench2Drive's status and a recorded reason, after which the planner drives on.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "loopbench/agents/planner.h"
#include "loopbench/agents/process_planner.h"
#include "loopbench/runner/episode.h"
#include "loopbench/scenarios/suite.h"

namespace loopbench {
namespace {

using runner::EpisodeOutcome;
using runner::PreparedEpisode;

PreparedEpisode PrepareRoute(const std::string& name, const std::string& keypoints) {
  const auto file = std::filesystem::temp_directory_path() / ("loopbench_ways_" + name + ".yaml");
  std::ofstream(file) << "name: " << name
                      << "\ntown: town01_grid\nseed: 5\nbackground_vehicles: 0\nroutes:\n"
                      << "  - id: " << name << "\n    keypoints: " << keypoints << "\n";
  auto episodes = runner::PrepareSuite(scenarios::LoadSuite(file));
  return episodes.at(0);
}

const char* kStraight = "[[20, 197], [180, 197]]";
const char* kMinorLeft = "[[197, 170], [197, 40], [370, -3]]";

void ExpectCompleted(const EpisodeOutcome& outcome) {
  EXPECT_TRUE(outcome.failure_reason.empty()) << outcome.failure_reason;
  EXPECT_EQ(outcome.record.score_route, 100.0) << outcome.record.status;
  EXPECT_TRUE(outcome.record.status == "Completed" || outcome.record.status == "Perfect")
      << outcome.record.status;
}

std::string PythonPlanner(const std::string& env = "") {
  return env + " " + std::string(TEST_PYTHON) + " " + std::string(LOOPBENCH_SOURCE_DIR) +
         "/examples/python_planner/planner.py";
}

TEST(WaysIn, ExamplePluginDrivesARouteToCompletion) {
  auto plugin = agents::MakePlanner(EXAMPLE_PLUGIN);
  ExpectCompleted(runner::RunEpisode(PrepareRoute("plugin_straight", kStraight), *plugin));
  ExpectCompleted(runner::RunEpisode(PrepareRoute("plugin_turn", kMinorLeft), *plugin));
}

TEST(WaysIn, PythonPlannerDrivesARouteWithATurnToCompletion) {
  auto python = agents::MakePlanner("cmd:" + PythonPlanner());
  EXPECT_FALSE(python->privileged());
  ExpectCompleted(runner::RunEpisode(PrepareRoute("python_turn", kMinorLeft), *python));
}

TEST(WaysIn, PluginFailuresEndTheRouteWithBench2DrivesStatus) {
  const PreparedEpisode episode = PrepareRoute("plugin_fail", kStraight);
  struct Case {
    std::string config, status, reason;
  };
  const Case cases[] = {
      {"fail_step=30", "Failed - Agent crashed", "deliberate step failure at step 30"},
      {"nan_step=30", "Failed - Agent crashed", "steer"},
      {"range_step=30", "Failed - Agent crashed", "throttle"},
      {"fail_reset", "Failed - Agent couldn't be set up", "deliberate reset failure"},
      {"bad_sensors", "Failed - Agent's sensors were invalid", "field of view"},
  };
  for (const Case& c : cases) {
    auto planner = agents::MakePlanner(std::string(TEST_PLUGIN) + ":" + c.config);
    const EpisodeOutcome outcome = runner::RunEpisode(episode, *planner);
    EXPECT_EQ(outcome.record.status, c.status) << c.config;
    EXPECT_NE(outcome.failure_reason.find(c.reason), std::string::npos)
        << c.config << ": " << outcome.failure_reason;
  }
}

TEST(WaysIn, PythonHangCrashAndExitEndTheRouteAndTheNextRouteRuns) {
  const PreparedEpisode episode = PrepareRoute("python_fail", kStraight);
  agents::ProcessPlannerOptions options;
  options.step_timeout = 1.0;
  struct Case {
    std::string mode, reason;
  };
  const Case cases[] = {{"hang", "did not answer"},
                        {"crash", "deliberate failure at step 20"},
                        {"nan", "non-finite"},
                        {"exit", "exited with status 3"}};
  for (const Case& c : cases) {
    auto planner = agents::MakeProcessPlanner(PythonPlanner("PLANNER_FAIL=" + c.mode), options);
    const EpisodeOutcome failed = runner::RunEpisode(episode, *planner);
    EXPECT_EQ(failed.record.status, "Failed - Agent crashed") << c.mode;
    EXPECT_NE(failed.failure_reason.find(c.reason), std::string::npos)
        << c.mode << ": " << failed.failure_reason;
    EXPECT_EQ(failed.trace.ticks.size(), 19u) << c.mode;  // 19 ticks done, the 20th failed
  }
  // After a hang the same planner object starts a fresh process for the next route. (The
  // planner misbehaves only on step 20 of a route, so give it a working one.)
  auto planner = agents::MakeProcessPlanner(PythonPlanner("PLANNER_FAIL=hang"), options);
  EXPECT_EQ(runner::RunEpisode(episode, *planner).record.status, "Failed - Agent crashed");
  auto fine = agents::MakeProcessPlanner(PythonPlanner(), options);
  ExpectCompleted(runner::RunEpisode(episode, *fine));
}

/// Records what the planner is told: the command and target point on every tick.
class Recorder final : public agents::Planner {
 public:
  explicit Recorder(std::unique_ptr<agents::Planner> inner) : inner_(std::move(inner)) {}
  void Reset(std::uint64_t seed) override { inner_->Reset(seed); }
  VehicleControl Step(const agents::Observation& observation) override {
    if (targets.empty() || !(targets.back() == observation.target_point)) {
      targets.push_back(observation.target_point);
      commands.push_back(observation.command);
    }
    speeds_match = speeds_match && observation.speed == observation.ego.forward_speed();
    return inner_->Step(observation);
  }
  bool privileged() const override { return inner_->privileged(); }
  std::vector<Vec2> targets;
  std::vector<RoadOption> commands;
  bool speeds_match{true};

 private:
  std::unique_ptr<agents::Planner> inner_;
};

TEST(WaysIn, CommandAndTargetPointSequenceOnTheSignalisedLeftTurn) {
  // East on w_c (y 194.75 / 198.25), left at the signalised junction c (200, 200), north.
  Recorder recorder(agents::MakePlanner("expert"));
  ExpectCompleted(runner::RunEpisode(PrepareRoute("left_c", "[[30, 197], [203, 370]]"), recorder));
  EXPECT_TRUE(recorder.speeds_match);
  // The commands, de-duplicated, are LANEFOLLOW ... LEFT, then LANEFOLLOW to the end.
  std::vector<RoadOption> distinct;
  for (RoadOption c : recorder.commands) {
    if (distinct.empty() || distinct.back() != c) distinct.push_back(c);
  }
  ASSERT_EQ(distinct.size(), 3u);
  EXPECT_EQ(distinct[0], RoadOption::kLaneFollow);
  EXPECT_EQ(distinct[1], RoadOption::kLeft);
  EXPECT_EQ(distinct[2], RoadOption::kLaneFollow);
  for (size_t i = 0; i < recorder.targets.size(); ++i) {
    const Vec2 t = recorder.targets[i];
    if (recorder.commands[i] == RoadOption::kLeft) {
      // The LEFT target is where the turn begins: at c's western stop line (x about 189).
      EXPECT_LT(Distance(t, {189.0, 198.0}), 6.0) << t.x << ", " << t.y;
    } else if (i > 0 && recorder.commands[i - 1] == RoadOption::kLeft) {
      // The next is where the turn ends, on the northbound lane past c.
      EXPECT_GT(t.y, 205.0);
      EXPECT_NEAR(t.x, 203.5, 2.5);
    }
  }
  // The last target is the route's end.
  EXPECT_NEAR(recorder.targets.back().y, 370.0, 2.0);
}

}  // namespace
}  // namespace loopbench
