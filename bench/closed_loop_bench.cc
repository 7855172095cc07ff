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
#include "loopbench/routes/road_network.h"
#include "loopbench/routes/route_planner.h"
#include "loopbench/routes/towns.h"
#include "loopbench/sim/ego_model.h"
#include "loopbench/sim/world.h"

namespace loopbench {
namespace {

constexpr std::uint64_t kSuiteSeed = 2026;  // town01_default's seed.
constexpr int kBackgroundVehicles = 30;

/// The first route of the default suite (signal_straight_east), planned once.
struct RouteSetup {
  std::filesystem::path town;
  TraceHeader header;
  std::vector<RoutePoint> global_plan;
};

const RouteSetup& Route() {
  static const RouteSetup setup = [] {
    RouteSetup built;
    built.town = routes::ResolveTown("town01_grid");
    const routes::RoadNetwork network = routes::RoadNetwork::Load(built.town);
    built.header.route_id = "signal_straight_east";
    built.header.route = routes::PlanRoute(network, {{20, 197}, {380, 197}}, "bench");
    built.header.stop_lines = routes::StopLinesOnRoute(network, built.header.route);
    built.global_plan = agents::DownsampleRoute(built.header.route);
    return built;
  }();
  return setup;
}

sim::WorldParams MakeWorldParams(const RouteSetup& route) {
  sim::WorldParams params;
  params.net_file = route.town;
  params.seed = MixSeed(kSuiteSeed, "traffic");
  params.ego_start = route.header.route.points.front().pose;
  params.background_vehicles = kBackgroundVehicles;
  return params;
}

/// One episode of the runner's loop (runner/src/episode.cc): observe, plan, step, record,
/// evaluate. Holds the one World of the process while it lives.
class Episode {
 public:
  explicit Episode(const RouteSetup& route)
      : route_(route),
        planner_(agents::MakePlanner("expert")),
        navigator_(route.global_plan),
        evaluator_(route.header),
        world_(MakeWorldParams(route)) {
    planner_->Reset(MixSeed(kSuiteSeed, "agent"));
  }

  void ReadSignals() {
    signals_.clear();
    for (const StopLine& line : route_.header.stop_lines) {
      signals_.push_back(world_.Signal(line.signal_id, line.link_index));
    }
  }

  agents::Observation Observe() {
    agents::Observation observation;
    observation.tick = world_.tick();
    observation.time = TickToSeconds(world_.tick());
    observation.ego = world_.ego();
    const RoutePoint& target = navigator_.Update(observation.ego.pose.position);
    observation.target_point = target.pose.position;
    observation.command = target.option;
    observation.global_plan = &route_.global_plan;
    // The expert is privileged: it reads the dense route, the actors and the lights.
    observation.dense_route = &route_.header.route;
    observation.actors = &world_.actors();
    observation.stop_lines = &route_.header.stop_lines;
    observation.signals = &signals_;
    return observation;
  }

  TickRecord Record() const {
    TickRecord record;
    record.tick = world_.tick();
    record.ego = world_.ego();
    record.contacts = world_.new_contacts();
    record.signals = signals_;
    double speed_sum = 0.0;
    for (const ActorView& actor : world_.actors()) {
      if (!actor.background || actor.kind != ActorKind::kVehicle) continue;
      ++record.background_vehicle_count;
      speed_sum += Norm(actor.velocity);
    }
    if (record.background_vehicle_count > 0) {
      record.background_mean_speed = speed_sum / record.background_vehicle_count;
    }
    return record;
  }

  /// One tick of the whole loop; false once the criteria end the route.
  bool Tick(TickRecord* record_out = nullptr) {
    ReadSignals();
    const VehicleControl control = planner_->Step(Observe());
    ValidateControl(control);
    world_.Step(control);
    ReadSignals();
    TickRecord record = Record();
    const bool going = evaluator_.Update(record) == metrics::EndReason::kNone;
    if (record_out != nullptr) *record_out = std::move(record);
    return going;
  }

  sim::World& world() { return world_; }
  agents::Planner& planner() { return *planner_; }
  const std::vector<SignalState>& signals() const { return signals_; }

 private:
  const RouteSetup& route_;
  std::unique_ptr<agents::Planner> planner_;
  agents::RouteNavigator navigator_;
  metrics::RouteEvaluator evaluator_;
  std::vector<SignalState> signals_;
  sim::World world_;  // Last: built after, destroyed before, what it is observed with.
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
    const RouteSetup& route = Route();
    Recording built;
    built.trace.header = route.header;
    Episode episode(route);
    // Snapshot mid-route, where traffic is around the ego (the route takes ~ 1000 ticks).
    constexpr Tick kSnapshotTick = 300;
    TickRecord record;
    bool going = true;
    while (going) {
      if (episode.world().tick() == kSnapshotTick) {
        built.ego = episode.world().ego();
        built.actors = episode.world().actors();
        episode.ReadSignals();
        built.signals = episode.signals();
        built.tick = kSnapshotTick;
      }
      going = episode.Tick(&record);
      built.trace.ticks.push_back(record);
    }
    return built;
  }();
  return recording;
}

void BM_WorldStep(benchmark::State& state) {
  const RouteSetup& route = Route();
  auto episode = std::make_unique<Episode>(route);
  for (auto _ : state) {
    if (!episode->Tick()) {
      // Starting SUMO is set-up, not a tick; one World at a time, so drop the old one first.
      state.PauseTiming();
      episode.reset();
      episode = std::make_unique<Episode>(route);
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
  const RouteSetup& route = Route();
  const Recording& recording = Recorded();
  std::unique_ptr<agents::Planner> planner = agents::MakePlanner("expert");
  planner->Reset(MixSeed(kSuiteSeed, "agent"));
  agents::RouteNavigator navigator(route.global_plan);
  agents::Observation observation;
  observation.tick = recording.tick;
  observation.time = TickToSeconds(recording.tick);
  observation.ego = recording.ego;
  const RoutePoint& target = navigator.Update(recording.ego.pose.position);
  observation.target_point = target.pose.position;
  observation.command = target.option;
  observation.global_plan = &route.global_plan;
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
