// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "loopbench/agents/planner.h"
#include "loopbench/common/trace.h"
#include "loopbench/metrics/criteria.h"
#include "loopbench/metrics/route_record.h"
#include "loopbench/routes/road_network.h"
#include "loopbench/scenarios/suite.h"

namespace loopbench::runner {

struct VideoOptions;

/// An episode checked and planned before anything is simulated: its net loaded, its route
/// planned. Immutable; shares the network with other episodes on the same town.
struct PreparedEpisode {
  scenarios::EpisodeSpec spec;
  std::shared_ptr<const routes::RoadNetwork> network;
  TraceHeader header;  ///< Route id, dense route, stop lines.
};

/// Loads every town and plans every route of the suite.
/// @throws InputError on the first bad net or route, naming the file, place and reason.
std::vector<PreparedEpisode> PrepareSuite(const scenarios::Suite& suite);

/// The status of a route whose scenario could not be set up on its map (it was not run).
inline constexpr const char* kScenarioRefusedStatus = metrics::kStatusScenarioRefused;

/// What one episode gives.
struct EpisodeOutcome {
  metrics::RouteRecord record;
  Trace trace;                 ///< Every tick, for recomputing scores and for tests.
  std::string failure_reason;  ///< Why the harness or planner ended it early, empty otherwise.
  std::vector<ActorView> final_actors;  ///< The other actors at the last tick (for pictures).
};

/// Runs one episode to its end. Never throws for planner or simulator failures: those end the
/// route with Bench2Drive's status and a recorded reason.
EpisodeOutcome RunEpisode(const PreparedEpisode& episode, agents::Planner& planner,
                          const metrics::CriteriaParams& criteria = {});
/// As above, also writing the route's video and infraction stills (VideoOptions).
EpisodeOutcome RunEpisode(const PreparedEpisode& episode, agents::Planner& planner,
                          const metrics::CriteriaParams& criteria, const VideoOptions& video);

/// The outcome of an episode that never drove (its set-up failed, or its worker process died
/// or hung and took its trace with it): no ticks, RC 0, the given status and reason.
EpisodeOutcome UnrunOutcome(const PreparedEpisode& episode, const std::string& status,
                            const std::string& reason,
                            const metrics::CriteriaParams& criteria = {});

}  // namespace loopbench::runner
