// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// Scenario routes in the real closed loop: the scenario's actors act, and they test something.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "loopbench/agents/planner.h"
#include "loopbench/metrics/criteria.h"
#include "loopbench/runner/episode.h"
#include "loopbench/scenarios/suite.h"

namespace loopbench::runner {
namespace {

const PreparedEpisode& Dev10Route(const std::string& type) {
  static const std::vector<PreparedEpisode> episodes =
      PrepareSuite(scenarios::LoadSuite(scenarios::ResolveSuite("dev10")));
  for (const auto& episode : episodes) {
    if (episode.spec.route_id.rfind(type, 0) == 0) return episode;
  }
  ADD_FAILURE() << "dev10 has no " << type << " route";
  return episodes.front();
}

TEST(ScenarioLoop, ThePedestrianBetweenParkedCarsStopsTheExpertAndHitsTheBlindBaseline) {
  const PreparedEpisode& episode = Dev10Route("ParkingCrossingPedestrian");
  ASSERT_TRUE(episode.spec.scenario) << "the route must carry its scenario";
  ASSERT_TRUE(episode.spec.refused.empty()) << episode.spec.refused;

  auto expert = agents::MakePlanner("expert");
  const EpisodeOutcome careful = RunEpisode(episode, *expert);
  EXPECT_TRUE(careful.failure_reason.empty()) << careful.failure_reason;
  EXPECT_TRUE(careful.record.infractions.at("collisions_pedestrian").empty());
  EXPECT_EQ(careful.record.score_route, 100.0);
  EXPECT_EQ(careful.record.scenario_type, "ParkingCrossingPedestrian");

  auto blind = agents::MakePlanner("lane-follow");
  const EpisodeOutcome reckless = RunEpisode(episode, *blind);
  EXPECT_EQ(reckless.record.infractions.at("collisions_pedestrian").size(), 1u);
  EXPECT_DOUBLE_EQ(reckless.record.score_penalty, 0.5);
}

// bench2drive220's YieldToEmergencyVehicle_1: the route (100 m) ends while the ambulance still
// follows the ego, so the yield test is judged at the route's end, from the trace alone.
TEST(ScenarioLoop, AnEmergencyVehicleStillBehindWhenTheRouteEndsIsAYieldInfraction) {
  const std::filesystem::path suite_file =
      std::filesystem::temp_directory_path() /
      ("loopbench_yield_suite_" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(suite_file) << "name: yield1\nseed: 2026\nbackground_vehicles: 0\nroutes:\n"
                            << "  - scenario: " << LOOPBENCH_SOURCE_DIR
                            << "/scenarios/suites/bench2drive220/YieldToEmergencyVehicle_1.yaml\n";
  const std::vector<PreparedEpisode> episodes = PrepareSuite(scenarios::LoadSuite(suite_file));
  std::filesystem::remove(suite_file);
  ASSERT_EQ(episodes.size(), 1u);
  ASSERT_TRUE(episodes[0].spec.refused.empty()) << episodes[0].spec.refused;

  auto blind = agents::MakePlanner("lane-follow");
  const EpisodeOutcome outcome = RunEpisode(episodes[0], *blind);
  EXPECT_EQ(outcome.record.status, "Completed");
  EXPECT_EQ(outcome.record.infractions.at("yield_emergency_vehicle_infractions"),
            std::vector<std::string>{"Agent failed to yield to an emergency vehicle"});
  EXPECT_DOUBLE_EQ(outcome.record.score_penalty, 0.7);
  ASSERT_FALSE(outcome.trace.ticks.empty());
  EXPECT_EQ(outcome.trace.ticks.back().emergency_vehicles_active.size(), 1u);
  // The same verdict from the recorded trace.
  const metrics::RouteRecord rescored = metrics::EvaluateTrace(outcome.trace);
  EXPECT_EQ(rescored.infractions, outcome.record.infractions);
  EXPECT_EQ(rescored.score_composed, outcome.record.score_composed);
}

TEST(ScenarioLoop, ARefusedScenarioIsRecordedAsNotRun) {
  PreparedEpisode episode = Dev10Route("ParkingCrossingPedestrian");
  episode.spec.refused = "scenario.yaml:3:5: unknown lane 'left' here";
  auto expert = agents::MakePlanner("expert");
  const EpisodeOutcome outcome = RunEpisode(episode, *expert);
  EXPECT_EQ(outcome.record.status, kScenarioRefusedStatus);
  EXPECT_EQ(outcome.record.score_composed, 0.0);
  EXPECT_TRUE(outcome.trace.ticks.empty());
  EXPECT_NE(outcome.failure_reason.find("unknown lane"), std::string::npos);
}

}  // namespace
}  // namespace loopbench::runner
