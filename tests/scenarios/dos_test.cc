// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// DOS (catalogue section 3): the four types parse, every dos100 case resolves on its town, and
// the walkers of DOS_01 / DOS_02 start at the time-to-arrival the DOS formulas give.
#include <cmath>
#include <filesystem>
#include <map>

#include <gtest/gtest.h>

#include "loopbench/routes/route_planner.h"
#include "loopbench/routes/towns.h"
#include "loopbench/scenarios/scenario_episode.h"
#include "loopbench/scenarios/scenario_file.h"
#include "loopbench/scenarios/suite.h"

#include "scenario_run.h"

namespace loopbench::scenarios {
namespace {

using test_support::kSuites;
using test_support::RecordingWorld;
using test_support::ScenarioRun;

/// Drives at `speed` until the named walker moves; returns the ego's time to arrival at the
/// collision point on the tick before it moved (the last tick the trigger did not hold).
double TimeToArrivalWhenWalkerStarts(ScenarioRun& run, const std::string& walker, double speed,
                                     double* first_moving_tta) {
  while (!run.episode().triggered()) run.Drive(speed, 0.05);
  const Pose2 collision = *run.episode().Point("collision");
  const Vec2 start = run.episode().FindActor(walker)->pose.position;
  double before = 0.0;
  for (int i = 0; i < 400; ++i) {
    before = Distance(run.ego().pose.position, collision.position) / speed;
    run.Drive(speed, 0.05);
    const auto* state = run.episode().FindActor(walker);
    if (state->removed || Distance(state->pose.position, start) > 1e-6) {
      *first_moving_tta = Distance(run.ego().pose.position, collision.position) / speed;
      return before;
    }
  }
  ADD_FAILURE() << walker << " never started";
  return 0.0;
}

TEST(DosTypes, FourTypesParseWithTheirNames) {
  for (const char* name : {"DOS_01", "DOS_02", "DOS_03", "DOS_04"}) {
    std::vector<Diagnostic> diagnostics;
    const Scenario scenario = ParseScenarioFile(ScenarioTypeFile(name), &diagnostics);
    EXPECT_TRUE(diagnostics.empty()) << name << ": " << diagnostics.front().ToString();
    EXPECT_EQ(scenario.type, name);
  }
}

TEST(DosTypes, Dos100HasTwentyFiveValidCasesPerTypeOnTheirTowns) {
  ScenarioValidator validator;
  std::map<std::string, int> per_type;
  for (const auto& entry : std::filesystem::directory_iterator(kSuites / "dos100")) {
    const auto diagnostics = validator.Validate(entry.path());
    EXPECT_TRUE(diagnostics.empty()) << diagnostics.front().ToString();
    const Scenario scenario = LoadScenario(entry.path());
    EXPECT_EQ(scenario.name.substr(0, 6), scenario.type) << entry.path();
    ++per_type[scenario.type];
  }
  EXPECT_EQ(per_type.size(), 4u);
  for (const auto& [type, count] : per_type) EXPECT_EQ(count, 25) << type;
}

// DOS_01: ego TTA(P) < D / 3.0 + 0.8 - 0.12 n_lanes, D = P to the walker on the sidewalk.
TEST(DosTrigger, ParkedCarsWalkerStartsAtTimeToArrivalOfTheFormula) {
  struct Case {
    const char* file;
    int lane_hops;
  };
  // Case 1: town08, trucks in the right lane, sidewalk next (1 hop); case 2: town04, trucks in
  // the right lane, a bike lane before the sidewalk (2 hops).
  for (const Case c : {Case{"dos100/DOS_01_1.yaml", 1}, Case{"dos100/DOS_01_2.yaml", 2}}) {
    for (const double speed : {3.0, 4.0}) {  // slow enough that T is outside the threshold
      ScenarioRun run(kSuites / c.file);
      while (!run.episode().triggered()) run.Drive(speed, 0.05);
      const Pose2 collision = *run.episode().Point("collision");
      const double d =
          Distance(collision.position, run.episode().FindActor("walker")->pose.position);
      const double threshold = d / 3.0 + 0.8 - 0.12 * c.lane_hops;
      double after = 0.0;
      const double before = TimeToArrivalWhenWalkerStarts(run, "walker", speed, &after);
      EXPECT_GE(before, threshold - 1e-6) << c.file << " at " << speed << " m/s";
      EXPECT_LT(after, threshold + 0.05 + 1e-6) << c.file;
      EXPECT_GT(after, 0.0);
    }
  }
}

// DOS_02: after 0.45 s idle, ego TTA(P) < D / 3.6 + 0.35 - 0.45, D = P to walker 1 (1.75 w).
TEST(DosTrigger, SuddenBrakeWalkersStartAtTimeToArrivalOfTheFormula) {
  for (const double speed : {5.0, 8.0}) {
    ScenarioRun run(kSuites / "dos100/DOS_02_1.yaml");
    while (!run.episode().triggered()) run.Drive(speed, 0.05);
    const Pose2 collision = *run.episode().Point("collision");
    const double d =
        Distance(collision.position, run.episode().FindActor("walker1")->pose.position);
    EXPECT_NEAR(d, 1.75 * 4.0, 0.05);  // town08: 4.0 m lanes
    const double threshold = d / 3.6 + 0.35 - 0.45;
    double after = 0.0;
    const double before = TimeToArrivalWhenWalkerStarts(run, "walker1", speed, &after);
    EXPECT_GE(before, threshold - 1e-6) << speed << " m/s";
    EXPECT_LT(after, threshold + 0.05 + 1e-6) << speed << " m/s";
  }
}

}  // namespace
}  // namespace loopbench::scenarios
