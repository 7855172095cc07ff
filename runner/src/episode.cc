// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include "loopbench/runner/episode.h"

#include <chrono>
#include <map>
#include <optional>
#include <string>

#include "loopbench/routes/route_planner.h"
#include "loopbench/runner/closed_loop.h"

namespace loopbench::runner {

std::vector<PreparedEpisode> PrepareSuite(const scenarios::Suite& suite) {
  std::map<std::filesystem::path, std::shared_ptr<const routes::RoadNetwork>> networks;
  std::vector<PreparedEpisode> prepared;
  for (const auto& spec : suite.episodes) {
    auto& network = networks[spec.town];
    if (!network) {
      network = std::make_shared<const routes::RoadNetwork>(routes::RoadNetwork::Load(spec.town));
    }
    PreparedEpisode episode{spec, network, {}};
    episode.header.route_id = spec.route_id;
    episode.header.route = routes::PlanRoute(*network, spec.keypoints, spec.source);
    episode.header.stop_lines = routes::StopLinesOnRoute(*network, episode.header.route);
    prepared.push_back(std::move(episode));
  }
  return prepared;
}

EpisodeOutcome RunEpisode(const PreparedEpisode& episode, agents::Planner& planner,
                          const metrics::CriteriaParams& criteria) {
  const auto wall_start = std::chrono::steady_clock::now();
  EpisodeOutcome outcome;
  std::string status_override;
  std::optional<ClosedLoop> loop;
  try {
    loop.emplace(episode, planner, criteria);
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
  }

  if (loop) {
    outcome.record = loop->evaluator().Finish(status_override);
    outcome.trace = loop->trace();
    outcome.final_actors = loop->actors();
    outcome.record.index = episode.spec.index;
    outcome.record.route_id = "RouteScenario_" + episode.spec.route_id + "_rep0";
    outcome.record.town = episode.spec.town_name;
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
  outcome.record.town = episode.spec.town_name;
  return outcome;
}

}  // namespace loopbench::runner
