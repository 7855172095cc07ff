// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include "loopbench/runner/episode.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <optional>
#include <string>

#include "loopbench/common/random.h"
#include "loopbench/routes/route_planner.h"
#include "loopbench/runner/closed_loop.h"
#include "loopbench/scenarios/scenario_episode.h"

namespace loopbench::runner {

namespace {

/// Stop signs whose approach the route drives, as RunningStopTest's trigger volumes: a box from
/// the stop line 3 m back along the lane, as wide as the lane, axis-aligned as CARLA tests it.
std::vector<StopSign> StopSignsOnRoute(const routes::RoadNetwork& network,
                                       const DenseRoute& route) {
  constexpr double kDepth = 3.0;       // m of lane before the line
  constexpr double kOnRoute = 2.0;     // m from a route point
  constexpr double kAligned = 0.7854;  // rad (45 degrees)
  std::vector<StopSign> signs;
  for (const routes::StopSignLine& line : network.StopSigns()) {
    const bool driven =
        std::any_of(route.points.begin(), route.points.end(), [&](const RoutePoint& p) {
          return Distance(p.pose.position, line.pose.position) < kOnRoute &&
                 std::abs(WrapAngle(p.pose.heading - line.pose.heading)) < kAligned;
        });
    if (!driven) continue;
    const Vec2 back = line.pose.Forward() * (-kDepth);
    const Vec2 corners[4] = {line.left, line.right, line.left + back, line.right + back};
    Vec2 low = corners[0];
    Vec2 high = corners[0];
    for (const Vec2& corner : corners) {
      low = {std::min(low.x, corner.x), std::min(low.y, corner.y)};
      high = {std::max(high.x, corner.x), std::max(high.y, corner.y)};
    }
    signs.push_back(
        {line.junction_id + "/" + line.lane_id, (low + high) * 0.5, (high - low) * 0.5});
  }
  return signs;
}

/// The record fields that say which route this was.
void DescribeRoute(const PreparedEpisode& episode, metrics::RouteRecord* record) {
  record->index = episode.spec.index;
  record->route_id = "RouteScenario_" + episode.spec.route_id + "_rep0";
  record->town = episode.spec.town_name;
  if (episode.spec.scenario) {
    const auto& scenario = *episode.spec.scenario;
    record->scenario_type = scenario.type.empty() ? scenario.name : scenario.type;
  }
  if (episode.spec.weather >= 0) record->weather_id = std::to_string(episode.spec.weather);
}

}  // namespace

std::vector<PreparedEpisode> PrepareSuite(const scenarios::Suite& suite) {
  std::map<std::filesystem::path, std::shared_ptr<const routes::RoadNetwork>> networks;
  std::vector<PreparedEpisode> prepared;
  for (const auto& spec : suite.episodes) {
    if (spec.town.empty() && !spec.refused.empty()) {
      // Refused for want of a map (a route file's town that is not available): not run.
      PreparedEpisode episode{spec, nullptr, {}};
      episode.header.route_id = spec.route_id;
      // Its record needs a route: the keypoints as the file gives them, unplanned.
      for (std::size_t i = 0; i < spec.keypoints.size(); ++i) {
        RoutePoint point;
        point.pose.position = spec.keypoints[i];
        const std::size_t j = i + 1 < spec.keypoints.size() ? i + 1 : i;
        const std::size_t k = j == i && i > 0 ? i - 1 : i;
        const Vec2 d = spec.keypoints[j] - spec.keypoints[k];
        point.pose.heading = std::atan2(d.y, d.x);
        episode.header.route.points.push_back(point);
      }
      prepared.push_back(std::move(episode));
      continue;
    }
    auto& network = networks[spec.town];
    if (!network) {
      network = std::make_shared<const routes::RoadNetwork>(routes::RoadNetwork::Load(spec.town));
    }
    PreparedEpisode episode{spec, network, {}};
    episode.header.route_id = spec.route_id;
    episode.header.route = routes::PlanRoute(*network, spec.keypoints, spec.source);
    episode.header.stop_lines = routes::StopLinesOnRoute(*network, episode.header.route);
    episode.header.stop_signs = StopSignsOnRoute(*network, episode.header.route);
    if (spec.scenario && episode.spec.refused.empty()) {
      // A scenario that cannot resolve on this map is recorded as not run; the suite goes on.
      const auto problems = scenarios::ScenarioEpisode::Check(
          spec.scenario, *network, episode.header.route, MixSeed(spec.seed, "scenario"));
      for (const auto& problem : problems) {
        if (!episode.spec.refused.empty()) episode.spec.refused += "; ";
        episode.spec.refused += problem.ToString();
      }
    }
    prepared.push_back(std::move(episode));
  }
  return prepared;
}

EpisodeOutcome RunEpisode(const PreparedEpisode& episode, agents::Planner& planner,
                          const metrics::CriteriaParams& criteria) {
  return RunEpisode(episode, planner, criteria, VideoOptions{});
}

EpisodeOutcome RunEpisode(const PreparedEpisode& episode, agents::Planner& planner,
                          const metrics::CriteriaParams& criteria, const VideoOptions& video) {
  if (!episode.spec.refused.empty()) {
    return UnrunOutcome(episode, kScenarioRefusedStatus, episode.spec.refused, criteria);
  }
  const auto wall_start = std::chrono::steady_clock::now();
  EpisodeOutcome outcome;
  std::string status_override;
  std::optional<ClosedLoop> loop;
  try {
    loop.emplace(episode, planner, criteria, video);
    while (loop->Tick() == metrics::EndReason::kNone) {
    }
  } catch (const AgentSensorError& error) {
    status_override = "Failed - Agent's sensors were invalid";
    outcome.failure_reason = error.what();
  } catch (const AgentSetupError& error) {
    status_override = "Failed - Agent couldn't be set up";
    outcome.failure_reason = error.what();
  } catch (const AgentError& error) {
    status_override = "Failed - Agent crashed";
    outcome.failure_reason = error.what();
  } catch (const SimulationError& error) {
    status_override = "Failed - Simulation crashed";
    outcome.failure_reason = error.what();
  } catch (const ScenarioRefusedError& error) {
    loop.reset();  // nothing of a refused scenario is scored
    status_override = kScenarioRefusedStatus;
    outcome.failure_reason = error.what();
  }

  if (loop) {
    outcome.record = loop->evaluator().Finish(status_override);
    outcome.trace = loop->trace();
    outcome.final_actors = loop->actors();
    outcome.record.index = episode.spec.index;
    outcome.record.route_id = "RouteScenario_" + episode.spec.route_id + "_rep0";
    DescribeRoute(episode, &outcome.record);
  } else {
    // The loop never started (the world or the planner could not be set up): nothing drove.
    outcome = UnrunOutcome(episode, status_override, outcome.failure_reason, criteria);
  }
  outcome.record.duration_system =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return outcome;
}

EpisodeOutcome UnrunOutcome(const PreparedEpisode& episode, const std::string& status,
                            const std::string& reason, const metrics::CriteriaParams& criteria) {
  EpisodeOutcome outcome;
  outcome.record = metrics::RouteEvaluator(episode.header, criteria).Finish(status);
  outcome.trace.header = episode.header;
  outcome.failure_reason = reason;
  outcome.record.index = episode.spec.index;
  outcome.record.route_id = "RouteScenario_" + episode.spec.route_id + "_rep0";
  DescribeRoute(episode, &outcome.record);
  return outcome;
}

}  // namespace loopbench::runner
