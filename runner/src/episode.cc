// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include "loopbench/runner/episode.h"

#include <chrono>
#include <map>
#include <optional>

#include "loopbench/agents/route_navigator.h"
#include "loopbench/common/error.h"
#include "loopbench/common/random.h"
#include "loopbench/routes/route_planner.h"
#include "loopbench/sim/world.h"

#include "scripted_actor.h"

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

namespace {

/// Everything an episode needs besides the world, owned per episode.
struct EpisodeLoop {
  const PreparedEpisode& episode;
  agents::Planner& planner;
  std::vector<RoutePoint> global_plan;
  agents::RouteNavigator navigator;
  std::vector<SignalState> signals;
  std::vector<ScriptedActorController> actors;

  EpisodeLoop(const PreparedEpisode& e, agents::Planner& p)
      : episode(e),
        planner(p),
        global_plan(agents::DownsampleRoute(e.header.route)),
        navigator(global_plan) {}

  void ReadSignals(const sim::World& world) {
    signals.clear();
    for (const StopLine& line : episode.header.stop_lines) {
      signals.push_back(world.Signal(line.signal_id, line.link_index));
    }
  }

  agents::Observation Observe(const sim::World& world) {
    agents::Observation observation;
    observation.tick = world.tick();
    observation.time = TickToSeconds(world.tick());
    observation.ego = world.ego();
    const RoutePoint& target = navigator.Update(observation.ego.pose.position);
    observation.target_point = target.pose.position;
    observation.command = target.option;
    observation.global_plan = &global_plan;
    if (planner.privileged()) {
      observation.dense_route = &episode.header.route;
      observation.actors = &world.actors();
      observation.stop_lines = &episode.header.stop_lines;
      observation.signals = &signals;
    }
    return observation;
  }

  TickRecord Record(const sim::World& world) const {
    TickRecord record;
    record.tick = world.tick();
    record.ego = world.ego();
    record.contacts = world.new_contacts();
    record.signals = signals;
    double speed_sum = 0.0;
    for (const ActorView& actor : world.actors()) {
      if (!actor.background || actor.kind != ActorKind::kVehicle) continue;
      ++record.background_vehicle_count;
      speed_sum += Norm(actor.velocity);
    }
    if (record.background_vehicle_count > 0) {
      record.background_mean_speed = speed_sum / record.background_vehicle_count;
    }
    return record;
  }
};

}  // namespace

EpisodeOutcome RunEpisode(const PreparedEpisode& episode, agents::Planner& planner,
                          const metrics::CriteriaParams& criteria) {
  const auto wall_start = std::chrono::steady_clock::now();
  EpisodeOutcome outcome;
  outcome.trace.header = episode.header;
  metrics::RouteEvaluator evaluator(episode.header, criteria);
  std::string status_override;

  try {
    sim::WorldParams params;
    params.net_file = episode.spec.town;
    params.seed = MixSeed(episode.spec.seed, "traffic");
    params.ego_start = episode.header.route.points.front().pose;
    params.background_vehicles = episode.spec.background_vehicles;
    sim::World world(params);

    EpisodeLoop loop(episode, planner);
    for (const auto& actor_spec : episode.spec.actors) {
      sim::ScriptedActorSpec spec{actor_spec.kind, actor_spec.pose, actor_spec.length,
                                  actor_spec.width};
      loop.actors.emplace_back(actor_spec, world.AddScriptedActor(spec));
    }

    try {
      planner.Reset(MixSeed(episode.spec.seed, "agent"));
    } catch (const std::exception& error) {
      status_override = "Failed - Agent couldn't be set up";
      outcome.failure_reason = error.what();
    }

    while (status_override.empty()) {
      loop.ReadSignals(world);
      VehicleControl control;
      try {
        control = planner.Step(loop.Observe(world));
        ValidateControl(control);
      } catch (const std::exception& error) {
        status_override = "Failed - Agent crashed";
        outcome.failure_reason = std::string("planner: ") + error.what();
        break;
      }
      for (auto& actor : loop.actors) {
        actor.Step(world.ego().pose.position, kTickSeconds);
        world.SetActorPose(actor.id(), actor.pose(), actor.velocity());
      }
      try {
        world.Step(control);
      } catch (const std::exception& error) {
        status_override = "Failed - Simulation crashed";
        outcome.failure_reason = std::string("simulation: ") + error.what();
        break;
      }
      loop.ReadSignals(world);
      outcome.trace.ticks.push_back(loop.Record(world));
      if (evaluator.Update(outcome.trace.ticks.back()) != metrics::EndReason::kNone) break;
    }
    outcome.final_actors = world.actors();
  } catch (const std::exception& error) {
    // The world could not be built (SUMO refused to start): nothing was driven.
    status_override = "Failed - Simulation crashed";
    outcome.failure_reason = std::string("simulation set-up: ") + error.what();
  }

  outcome.record = evaluator.Finish(status_override);
  outcome.record.index = episode.spec.index;
  outcome.record.route_id = "RouteScenario_" + episode.spec.route_id + "_rep0";
  outcome.record.town = episode.spec.town_name;
  outcome.record.duration_system =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return outcome;
}

}  // namespace loopbench::runner
