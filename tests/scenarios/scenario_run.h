// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// Test support shared by the scenario tests: a world that records what a scenario asks of it,
// and a scenario run with an ego that follows the route at a set speed.
#pragma once

#include <cmath>
#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "loopbench/routes/route_planner.h"
#include "loopbench/routes/towns.h"
#include "loopbench/scenarios/scenario_episode.h"
#include "loopbench/scenarios/scenario_file.h"

namespace loopbench::scenarios::test_support {

inline const std::filesystem::path kSuites =
    std::filesystem::path(LOOPBENCH_SOURCE_DIR) / "scenarios/suites";

/// A world that records what the scenario asks of it.
class RecordingWorld : public ScenarioWorld {
 public:
  ActorId Spawn(const ActorSpawn& spawn) override {
    spawns.push_back(spawn);
    return ActorId{static_cast<std::uint32_t>(spawns.size())};
  }
  void Move(ActorId, const Pose2&, Vec2) override {}
  void Remove(ActorId) override { ++removed; }
  void OverrideSignal(const std::string& signal, int link, SignalState state) override {
    overrides.push_back({signal + "#" + std::to_string(link), state});
  }
  void ReleaseSignals() override { ++releases; }
  void Background(const BackgroundHook& hook) override { hooks.push_back(hook); }

  std::vector<ActorSpawn> spawns;
  std::vector<std::pair<std::string, SignalState>> overrides;
  std::vector<BackgroundHook> hooks;
  int removed{0};
  int releases{0};
};

/// A scenario file on its town and route, run with an ego that follows the route at a set speed.
class ScenarioRun {
 public:
  explicit ScenarioRun(const std::filesystem::path& file, std::uint64_t seed = 1) {
    scenario_ = std::make_shared<const Scenario>(LoadScenario(file));
    network_ = std::make_unique<routes::RoadNetwork>(
        routes::RoadNetwork::Load(routes::ResolveTown(scenario_->town)));
    route_ = routes::PlanRoute(*network_, scenario_->keypoints, file.string());
    episode_ = std::make_unique<ScenarioEpisode>(scenario_, *network_, route_, seed);
    ego_.pose = episode_->ego_start().value_or(route_.points.front().pose);
  }

  /// Moves the ego `speed` m/s along the route (or along `lateral` m to its left) for `seconds`.
  void Drive(double speed, double seconds, double lateral = 0.0) {
    if (!started_) {
      episode_->Start(world);
      started_ = true;
    }
    const int ticks = static_cast<int>(std::lround(seconds / kTickSeconds));
    for (int i = 0; i < ticks && !episode_->ended(); ++i) {
      s_ += speed * kTickSeconds;
      const Pose2 centre = PoseAt(s_);
      ego_.pose = {centre.ToWorld({0.0, lateral}), centre.heading};
      ego_.velocity = centre.Forward() * speed;
      last_ = episode_->Tick(tick_++, ego_, {});
      for (const auto& event : last_.events) events.push_back(event);
    }
  }

  Pose2 PoseAt(double s) const {
    double covered = 0.0;
    for (size_t i = 1; i < route_.points.size(); ++i) {
      const Pose2& a = route_.points[i - 1].pose;
      const double step = Distance(a.position, route_.points[i].pose.position);
      if (covered + step >= s) {
        const Vec2 d = route_.points[i].pose.position - a.position;
        return {a.position + d * ((s - covered) / step), std::atan2(d.y, d.x)};
      }
      covered += step;
    }
    return route_.points.back().pose;
  }

  ScenarioEpisode& episode() { return *episode_; }
  const routes::RoadNetwork& network() const { return *network_; }
  const EgoState& ego() const { return ego_; }
  const DenseRoute& route() const { return route_; }
  double s() const { return s_; }

  RecordingWorld world;
  std::vector<CriterionEvent> events;

 private:
  std::shared_ptr<const Scenario> scenario_;
  std::unique_ptr<routes::RoadNetwork> network_;
  DenseRoute route_;
  std::unique_ptr<ScenarioEpisode> episode_;
  EgoState ego_;
  ScenarioTickResult last_;
  bool started_{false};
  Tick tick_{0};
  double s_{0.0};
};

}  // namespace loopbench::scenarios::test_support
