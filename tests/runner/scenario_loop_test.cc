// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// Scenario routes in the real closed loop: the scenario's actors act, and they test something.
#include <gtest/gtest.h>

#include "loopbench/agents/planner.h"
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
