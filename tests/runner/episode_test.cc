// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// End-to-end episodes with real SUMO (libsumo), the real ego model and Box2D contacts on the
// first built-in town.
#include "loopbench/runner/episode.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "loopbench/agents/planner.h"
#include "loopbench/scenarios/suite.h"

namespace loopbench::runner {
namespace {

/// Writes a one-route suite on town01_grid and prepares it.
std::vector<PreparedEpisode> PrepareOneRoute(const std::string& name, const std::string& route_yaml,
                                             int background_vehicles) {
  const auto file = std::filesystem::temp_directory_path() / ("loopbench_" + name + ".yaml");
  std::ofstream(file) << "name: " << name << "\ntown: town01_grid\nseed: 11\nbackground_vehicles: "
                      << background_vehicles << "\nroutes:\n"
                      << route_yaml;
  return PrepareSuite(scenarios::LoadSuite(file));
}

TEST(Episode, ExpertDrivesAShortRouteToItsEndAt20Hz) {
  const auto episodes =
      PrepareOneRoute("short", "  - id: short\n    keypoints: [[20, 197], [180, 197]]\n", 10);
  ASSERT_EQ(episodes.size(), 1u);
  auto expert = agents::MakePlanner("expert");
  const EpisodeOutcome outcome = RunEpisode(episodes[0], *expert);

  EXPECT_TRUE(outcome.failure_reason.empty()) << outcome.failure_reason;
  EXPECT_EQ(outcome.record.score_route, 100.0);
  EXPECT_TRUE(outcome.record.status == "Completed" || outcome.record.status == "Perfect")
      << outcome.record.status;
  // One record per 0.05 s tick, counted from 1 without gaps.
  ASSERT_FALSE(outcome.trace.ticks.empty());
  for (size_t i = 0; i < outcome.trace.ticks.size(); ++i) {
    ASSERT_EQ(outcome.trace.ticks[i].tick, static_cast<Tick>(i + 1));
  }
  EXPECT_DOUBLE_EQ(outcome.record.duration_game,
                   0.05 * static_cast<double>(outcome.trace.ticks.size()));
  // The ego ends near the last route point, having driven the route rather than jumped.
  const Vec2 end = episodes[0].header.route.points.back().pose.position;
  EXPECT_LT(Distance(outcome.trace.ticks.back().ego.pose.position, end), 10.0);
  EXPECT_GT(outcome.trace.ticks.size(), 160u / 14u * 20u);  // slower than 14 m/s on average
}

TEST(Episode, ScriptedVehicleDrivenIntoTheEgoIsOneVehicleCollision) {
  // The ego (blind lane-follow, so it does not brake) drives east; a car comes head-on in the
  // ego's lane once the ego is within 45 m.
  const auto episodes = PrepareOneRoute(
      "collision",
      "  - id: head_on\n    keypoints: [[20, 197], [180, 197]]\n    actors:\n"
      "      - {kind: vehicle, pose: [110, 0, 180], speed: 6, trigger_distance: 45}\n",
      0);
  ASSERT_EQ(episodes.size(), 1u);
  // Put the car exactly on the ego's lane centre 90 m down the route.
  PreparedEpisode episode = episodes[0];
  const auto& points = episode.header.route.points;
  ASSERT_GT(points.size(), 100u);
  episode.spec.actors[0].pose.position = points[90].pose.position;
  episode.spec.actors[0].pose.heading = points[90].pose.heading + 3.14159265358979;

  auto blind = agents::MakePlanner("lane-follow");
  const EpisodeOutcome outcome = RunEpisode(episode, *blind);
  EXPECT_TRUE(outcome.failure_reason.empty()) << outcome.failure_reason;
  EXPECT_EQ(outcome.record.infractions.at("collisions_vehicle").size(), 1u);
  EXPECT_EQ(outcome.record.infractions.at("collisions_pedestrian").size(), 0u);
  EXPECT_DOUBLE_EQ(outcome.record.score_penalty, 0.6);
  EXPECT_NEAR(outcome.record.score_composed, outcome.record.score_route * 0.6, 1e-6);
}

TEST(Episode, ExpertFollowsASlowCarWithoutTouchingIt) {
  const auto episodes =
      PrepareOneRoute("follow",
                      "  - id: follow\n    keypoints: [[20, 197], [380, 197]]\n    actors:\n"
                      "      - {kind: vehicle, pose: [0, 0, 0], speed: 4}\n",
                      0);
  PreparedEpisode episode = episodes[0];
  // A car 30 m ahead in the ego's lane, driving the same way at 4 m/s from the start.
  const auto& points = episode.header.route.points;
  episode.spec.actors[0].pose = points[30].pose;
  auto expert = agents::MakePlanner("expert");
  const EpisodeOutcome outcome = RunEpisode(episode, *expert);
  EXPECT_TRUE(outcome.record.infractions.at("collisions_vehicle").empty());
  // It caught up and followed: at some point it drove at the leader's speed, well below its
  // free speed, with the gap kept.
  bool followed = false;
  for (const TickRecord& tick : outcome.trace.ticks) {
    if (tick.tick > 300 && std::abs(tick.ego.speed() - 4.0) < 0.5) followed = true;
  }
  EXPECT_TRUE(followed);
}

TEST(Episode, ExpertDrivesTheDefaultSuiteWithoutInfractions) {
  const auto episodes =
      PrepareSuite(scenarios::LoadSuite(scenarios::ResolveSuite(scenarios::kDefaultSuite)));
  ASSERT_EQ(episodes.size(), 5u);
  auto expert = agents::MakePlanner("expert");
  for (const auto& episode : episodes) {
    const EpisodeOutcome outcome = RunEpisode(episode, *expert);
    EXPECT_EQ(outcome.record.status, "Completed") << episode.spec.route_id;
    EXPECT_EQ(outcome.record.score_composed, 100.0) << episode.spec.route_id;
    EXPECT_TRUE(outcome.record.infractions.at("red_light").empty()) << episode.spec.route_id;
  }
}

/// A planner that fails on its tenth step, as a buggy network might.
class ThrowingPlanner final : public agents::Planner {
 public:
  void Reset(std::uint64_t /*seed*/) override { steps_ = 0; }
  VehicleControl Step(const agents::Observation& /*observation*/) override {
    if (++steps_ == 10) throw std::runtime_error("CUDA out of memory (simulated)");
    return {0.0, 0.5, 0.0};
  }
  bool privileged() const override { return false; }

 private:
  int steps_{0};
};

/// A planner that returns NaN steering.
class NanPlanner final : public agents::Planner {
 public:
  void Reset(std::uint64_t /*seed*/) override {}
  VehicleControl Step(const agents::Observation& /*observation*/) override {
    return {std::nan(""), 0.5, 0.0};
  }
  bool privileged() const override { return false; }
};

TEST(Episode, PlannerFailuresCostTheRouteWithBench2DriveStatus) {
  const auto episodes =
      PrepareOneRoute("failing", "  - id: f\n    keypoints: [[20, 197], [180, 197]]\n", 0);
  ThrowingPlanner throwing;
  const EpisodeOutcome crashed = RunEpisode(episodes[0], throwing);
  EXPECT_EQ(crashed.record.status, "Failed - Agent crashed");
  EXPECT_NE(crashed.failure_reason.find("CUDA out of memory"), std::string::npos);
  EXPECT_EQ(crashed.trace.ticks.size(), 9u);

  NanPlanner nan_planner;
  const EpisodeOutcome invalid = RunEpisode(episodes[0], nan_planner);
  EXPECT_EQ(invalid.record.status, "Failed - Agent crashed");
  EXPECT_NE(invalid.failure_reason.find("steer"), std::string::npos) << invalid.failure_reason;

  // The process is fine afterwards: the next route runs normally.
  auto expert = agents::MakePlanner("expert");
  EXPECT_EQ(RunEpisode(episodes[0], *expert).record.score_route, 100.0);
}

}  // namespace
}  // namespace loopbench::runner
