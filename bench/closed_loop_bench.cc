// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// The closed loop on the built-in town, whole and by parts, so that the slowest part is known.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <utility>
#include <vector>

#include <benchmark/benchmark.h>

#include "loopbench/agents/planner.h"
#include "loopbench/agents/route_navigator.h"
#include "loopbench/common/random.h"
#include "loopbench/common/trace.h"
#include "loopbench/metrics/criteria.h"
#include "loopbench/runner/closed_loop.h"
#include "loopbench/scenarios/suite.h"
#include "loopbench/sim/ego_model.h"
#include "loopbench/sim/world.h"

namespace loopbench {
namespace {

/// The first route of the default suite (signal_straight_east), prepared as the runner does.
const runner::PreparedEpisode& Route() {
  static const runner::PreparedEpisode episode = [] {
    const auto suite = scenarios::LoadSuite(scenarios::ResolveSuite(scenarios::kDefaultSuite));
    return runner::PrepareSuite(suite).front();
  }();
  return episode;
}

sim::WorldParams MakeWorldParams(const runner::PreparedEpisode& episode) {
  sim::WorldParams params;
  params.net_file = episode.spec.town;
  params.seed = MixSeed(episode.spec.seed, "traffic");
  params.ego_start = episode.header.route.points.front().pose;
  params.background_vehicles = episode.spec.background_vehicles;
  return params;
}

/// The runner's closed loop with the expert (it holds the process's one World while it lives).
struct ExpertLoop {
  // Named, not a default-argument temporary: GCC 12 warns (falsely) of a dangling pointer.
  static inline const metrics::CriteriaParams kCriteria{};
  std::unique_ptr<agents::Planner> planner{agents::MakePlanner("expert")};
  runner::ClosedLoop loop{Route(), *planner, kCriteria};
};

/// A whole recorded episode plus a snapshot of one tick, for the part benchmarks.
struct Recording {
  Trace trace;
  EgoState ego;
  std::vector<ActorView> actors;
  std::vector<SignalState> signals;
  Tick tick{0};
};

const Recording& Recorded() {
  static const Recording recording = [] {
    Recording built;
    ExpertLoop expert;
    // Snapshot mid-route, where traffic is around the ego (the route takes ~ 1000 ticks).
    constexpr Tick kSnapshotTick = 300;
    while (expert.loop.Tick() == metrics::EndReason::kNone) {
      const TickRecord& last = expert.loop.trace().ticks.back();
      if (last.tick == kSnapshotTick) {
        built.ego = last.ego;
        built.actors = expert.loop.actors();
        built.signals = last.signals;
        built.tick = kSnapshotTick;
      }
    }
    built.trace = expert.loop.trace();
    return built;
  }();
  return recording;
}

void BM_WorldStep(benchmark::State& state) {
  auto expert = std::make_unique<ExpertLoop>();
  for (auto _ : state) {
    if (expert->loop.Tick() != metrics::EndReason::kNone) {
      // Starting SUMO is set-up, not a tick; one World at a time, so drop the old one first.
      state.PauseTiming();
      expert.reset();
      expert = std::make_unique<ExpertLoop>();
      state.ResumeTiming();
    }
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_WorldStep)->Unit(benchmark::kMicrosecond);

void BM_SumoStepOnly(benchmark::State& state) {
  // The ego stands braked at the route start: the tick is SUMO plus the ego mirror and contacts.
  sim::World world(MakeWorldParams(Route()));
  VehicleControl hold;
  hold.brake = 1.0;
  for (auto _ : state) {
    world.Step(hold);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SumoStepOnly)->Unit(benchmark::kMicrosecond);

void BM_EgoModelStep(benchmark::State& state) {
  // A steady turn with throttle: every actuator limit and the drag are exercised.
  sim::EgoModel model(sim::EgoModelParams{}, Pose2{}, 8.0);
  VehicleControl control;
  control.steer = 0.1;
  control.throttle = 0.4;
  for (auto _ : state) {
    model.Step(control, kTickSeconds);
    benchmark::DoNotOptimize(model.state());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_EgoModelStep)->Unit(benchmark::kNanosecond);

void BM_ExpertStep(benchmark::State& state) {
  const runner::PreparedEpisode& route = Route();
  const Recording& recording = Recorded();
  std::unique_ptr<agents::Planner> planner = agents::MakePlanner("expert");
  planner->Reset(MixSeed(route.spec.seed, "agent"));
  const std::vector<RoutePoint> global_plan = agents::DownsampleRoute(route.header.route);
  agents::RouteNavigator navigator(global_plan);
  agents::Observation observation;
  observation.tick = recording.tick;
  observation.time = TickToSeconds(recording.tick);
  observation.ego = recording.ego;
  const RoutePoint& target = navigator.Update(recording.ego.pose.position);
  observation.target_point = target.pose.position;
  observation.command = target.option;
  observation.global_plan = &global_plan;
  observation.dense_route = &route.header.route;
  observation.actors = &recording.actors;
  observation.stop_lines = &route.header.stop_lines;
  observation.signals = &recording.signals;
  for (auto _ : state) {
    VehicleControl control = planner->Step(observation);
    benchmark::DoNotOptimize(control);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["actors"] = static_cast<double>(recording.actors.size());
}
BENCHMARK(BM_ExpertStep)->Unit(benchmark::kNanosecond);

void BM_RouteEvaluatorUpdate(benchmark::State& state) {
  const Recording& recording = Recorded();
  const std::vector<TickRecord>& ticks = recording.trace.ticks;
  auto evaluator = std::make_unique<metrics::RouteEvaluator>(recording.trace.header);
  size_t next = 0;
  for (auto _ : state) {
    const metrics::EndReason reason = evaluator->Update(ticks[next]);
    benchmark::DoNotOptimize(reason);
    if (++next == ticks.size() || reason != metrics::EndReason::kNone) {
      // Replay the trace from its start with a fresh evaluator (set-up, not timed).
      state.PauseTiming();
      evaluator = std::make_unique<metrics::RouteEvaluator>(recording.trace.header);
      next = 0;
      state.ResumeTiming();
    }
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["trace_ticks"] = static_cast<double>(ticks.size());
}
BENCHMARK(BM_RouteEvaluatorUpdate)->Unit(benchmark::kNanosecond);

}  // namespace
}  // namespace loopbench
