// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// The World alone (no planner, no criteria, no cameras) on a Bench2Drive-like route of the
// built-in town, whole and by parts: SUMO, contacts, controllers; the rest is the difference.
#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "loopbench/common/random.h"
#include "loopbench/routes/towns.h"
#include "loopbench/sim/controllers.h"
#include "loopbench/sim/world.h"

#include "contact_detector.h"  // sim's private Box2D bridge, benchmarked on its own
#include "sumo_traffic.h"      // sim's private libsumo bridge, likewise

namespace loopbench {
namespace {

// town01_grid: north on s_c_1 (x = 205.25) from y = 20, straight over the signalised junction c
// (200, 200) and on along c_n_1 to y = 380: 360 m, as long as the longer Bench2Drive routes.
constexpr double kRouteX = 205.25;
constexpr double kStartY = 20.0;
constexpr double kEndY = 380.0;
constexpr int kBackground = 30;  // the runner's default background traffic
constexpr double kCruise = 8.0;  // m/s

sim::WorldParams RouteParams() {
  sim::WorldParams params;
  params.net_file = routes::ResolveTown("town01_grid");
  params.seed = 2026;
  params.ego_start = Pose2{{kRouteX, kStartY}, 0.5 * std::numbers::pi};
  params.background_vehicles = kBackground;
  params.ego_route = {{kRouteX, kStartY}, {kRouteX, kEndY}};
  return params;
}

// The scenario part: an opposite-lane actor flow on c_s_1 (x = 194.75, southbound) and a walker.
void AddScenario(sim::World* world) {
  const sim::Path opposite({{194.75, 380.0}, {194.75, 20.0}});
  world->AddController(sim::MakeOppositeActorFlow("flow", opposite, 20.0, 40.0, kCruise));
  const ActorId walker = world->AddActor(sim::ActorSpec::Of(
      ActorSubtype::kPedestrian, Pose2{{209.0, 150.0}, std::numbers::pi}, "walker"));
  world->AddController(sim::MakeWalkerCross(walker, 20.0, 1.5, 10.0));
}

// Speed and lane keeping by two proportional laws: the "planner" costs nothing here.
VehicleControl Drive(const EgoState& ego) {
  const double speed_error = kCruise - ego.speed();
  const double lateral_error = ego.pose.position.x - kRouteX;  // > 0: right of the lane: steer left
  const double heading_error = WrapAngle(ego.pose.heading - 0.5 * std::numbers::pi);
  VehicleControl control;
  control.throttle = std::clamp(0.5 * speed_error, 0.0, 1.0);
  control.brake = std::clamp(-0.5 * speed_error, 0.0, 1.0);
  control.steer = std::clamp(0.3 * lateral_error + 1.5 * heading_error, -1.0, 1.0);
  return control;
}

/// Steps a World on the route (restarted at its end or after 100 s), with the scenario's
/// controllers when `scenario`, driven or held by the brake.
void RunTicks(benchmark::State& state, const sim::WorldParams& params, bool scenario, bool drive) {
  std::unique_ptr<sim::World> world;
  auto restart = [&] {
    world.reset();
    world = std::make_unique<sim::World>(params);
    if (scenario) AddScenario(world.get());
  };
  restart();
  std::size_t actors = 0;
  for (auto _ : state) {
    const VehicleControl control = drive ? Drive(world->ego()) : VehicleControl{.brake = 1.0};
    world->Step(control);
    actors += world->actors().size();
    if (world->ego().pose.position.y > kEndY || world->tick() >= 2000) {
      state.PauseTiming();
      restart();
      state.ResumeTiming();
    }
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["actors"] = static_cast<double>(actors) /
                             static_cast<double>(std::max<std::int64_t>(1, state.iterations()));
}

void RunWorld(benchmark::State& state, bool scenario, bool drive) {
  RunTicks(state, RouteParams(), scenario, drive);
}

/// The whole World::Step: ego model, controllers, SUMO with 30 vehicles, contacts.
void BM_SimTick(benchmark::State& state) { RunWorld(state, true, true); }
BENCHMARK(BM_SimTick)->Unit(benchmark::kMicrosecond);

/// The same without the scenario's controllers and actors.
void BM_SimTickNoControllers(benchmark::State& state) { RunWorld(state, false, true); }
BENCHMARK(BM_SimTickNoControllers)->Unit(benchmark::kMicrosecond);

/// Recorded actors of the route at tick 300, for the part benchmarks.
struct Snapshot {
  EgoState ego;
  std::vector<ActorView> actors;
};
/// The ego and the actors at tick 300 of a World on the route with the scenario, driven.
Snapshot RecordAtTick300(const sim::WorldParams& params) {
  sim::World world(params);
  AddScenario(&world);
  for (int tick = 0; tick < 300; ++tick) world.Step(Drive(world.ego()));
  return Snapshot{world.ego(), world.actors()};
}
const Snapshot& Recorded() {
  static const Snapshot snapshot = RecordAtTick300(RouteParams());
  return snapshot;
}

/// One ContactDetector::Update (Box2D) per iteration with the ego and the recorded actors,
/// moving the actors a little every tick as the world does.
void RunContacts(benchmark::State& state, const Snapshot& snapshot) {
  sim::ContactDetector detector(snapshot.ego.pose.position);
  std::vector<sim::Footprint> footprints;
  for (const ActorView& actor : snapshot.actors) {
    footprints.push_back(
        sim::Footprint{actor.id, actor.kind, actor.pose, actor.length, actor.width});
  }
  const sim::Footprint ego{ActorId{}, ActorKind::kVehicle, snapshot.ego.pose, snapshot.ego.length,
                           snapshot.ego.width};
  std::int64_t tick = 0;
  for (auto _ : state) {
    const double shift = 0.01 * static_cast<double>(tick++ % 100);
    for (std::size_t i = 0; i < footprints.size(); ++i) {
      footprints[i].pose.position = snapshot.actors[i].pose.position + Vec2{0.0, shift};
    }
    benchmark::DoNotOptimize(detector.Update(ego, footprints));
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["actors"] = static_cast<double>(footprints.size());
}

/// Box2D contacts over the recorded actors of the default-background route.
void BM_SimContacts(benchmark::State& state) { RunContacts(state, Recorded()); }
BENCHMARK(BM_SimContacts)->Unit(benchmark::kMicrosecond);

/// A ControllerContext over the recorded snapshot plus the actors the controller spawns.
class FakeContext final : public sim::ControllerContext {
 public:
  explicit FakeContext(const Snapshot& snapshot) : ego_(snapshot.ego), actors_(snapshot.actors) {}
  Tick tick() const override { return 0; }
  const EgoState& ego() const override { return ego_; }
  const std::vector<ActorView>& actors() const override { return actors_; }
  SignalState Signal(const std::string&, int) const override { return SignalState::kGreen; }
  const std::vector<ContactEvent>& new_contacts() const override { return contacts_; }
  ActorId TrySpawn(const sim::ActorSpec& spec) override {
    ActorView view;
    view.id = ActorId{next_id_++};  // above every recorded id: the list stays sorted
    view.pose = spec.pose;
    view.length = spec.length;
    view.width = spec.width;
    actors_.push_back(view);
    return view.id;
  }
  void Remove(ActorId id) override {
    actors_.erase(std::remove_if(actors_.begin(), actors_.end(),
                                 [id](const ActorView& a) { return a.id == id; }),
                  actors_.end());
  }
  void SetPose(ActorId id, const Pose2& pose, Vec2 velocity) override {
    for (ActorView& actor : actors_) {
      if (actor.id == id) {
        actor.pose = pose;
        actor.velocity = velocity;
      }
    }
    ++poses_;
  }
  std::int64_t poses() const { return poses_; }

 private:
  EgoState ego_;
  std::vector<ActorView> actors_;
  std::vector<ContactEvent> contacts_;
  std::uint32_t next_id_{1000000};
  std::int64_t poses_{0};
};

/// One tick of a BasicAgent flow with 10 cars on the path, each looking for obstacles among the
/// ego and the recorded actors (the controllers' whole cost in a tick).
void BM_SimControllers(benchmark::State& state) {
  const Snapshot& snapshot = Recorded();
  FakeContext context(snapshot);
  sim::FlowParams params;
  params.name = "bench";
  params.path = sim::Path({{194.75, 380.0}, {194.75, 20.0}});
  params.gap_min = 20.0;
  params.gap_max = 40.0;
  params.speed = kCruise;
  params.initial_actors = true;
  params.constant_until_contact = false;
  params.detection.base_vehicle_threshold = 10.0;
  params.detection.detection_speed_ratio = 1.6;
  auto flow = sim::MakeFlow(params);
  flow->Start(context, MixSeed(2026, "bench"));
  for (auto _ : state) flow->Step(context, kTickSeconds);
  state.SetItemsProcessed(state.iterations());
  state.counters["poses_per_tick"] =
      static_cast<double>(context.poses()) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_SimControllers)->Unit(benchmark::kMicrosecond);

// ---------------------------------------------------------------------------------------------
// The kBench2Drive background (BackgroundActivity's density near the ego) on the same route.

sim::WorldParams Bench2DriveParams(int pedestrians) {
  sim::WorldParams params = RouteParams();
  params.background_mode = sim::BackgroundMode::kBench2Drive;
  params.background_pedestrians = pedestrians;
  return params;
}

void RunBench2Drive(benchmark::State& state, bool scenario, int pedestrians) {
  RunTicks(state, Bench2DriveParams(pedestrians), scenario, true);
}

/// The whole World::Step with the kBench2Drive background and the scenario's flow and walker.
void BM_SimTickBench2Drive(benchmark::State& state) { RunBench2Drive(state, true, 0); }
BENCHMARK(BM_SimTickBench2Drive)->Unit(benchmark::kMicrosecond);

/// The same without the scenario.
void BM_SimTickBench2DriveNoControllers(benchmark::State& state) {
  RunBench2Drive(state, false, 0);
}
BENCHMARK(BM_SimTickBench2DriveNoControllers)->Unit(benchmark::kMicrosecond);

/// With 20 SUMO pedestrians near the ego as well (town01_grid has sidewalks and crossings).
void BM_SimTickBench2DrivePedestrians(benchmark::State& state) { RunBench2Drive(state, true, 20); }
BENCHMARK(BM_SimTickBench2DrivePedestrians)->Unit(benchmark::kMicrosecond);

/// SUMO alone (sim's SumoTraffic: the mirrored ego, one simulation step, reading the traffic
/// back, the density rules) with the ego moved along the route at the cruise speed.
void BM_SimSumoBench2Drive(benchmark::State& state) {
  const sim::WorldParams world = Bench2DriveParams(0);
  sim::SumoTrafficParams params;
  params.net_file = world.net_file;
  params.seed = world.seed;
  params.ego_start = world.ego_start;
  params.ego_route = world.ego_route;
  params.density = true;
  std::uint32_t next_id = 1;
  auto traffic = std::make_unique<sim::SumoTraffic>(params, [&] { return ActorId{next_id++}; });
  Pose2 ego = world.ego_start;
  for (auto _ : state) {
    ego.position.y += kCruise * kTickSeconds;
    if (ego.position.y > kEndY) {
      state.PauseTiming();
      traffic.reset();
      traffic = std::make_unique<sim::SumoTraffic>(params, [&] { return ActorId{next_id++}; });
      ego = world.ego_start;
      state.ResumeTiming();
    }
    traffic->SetEgo(ego, kCruise);
    traffic->Step();
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SimSumoBench2Drive)->Unit(benchmark::kMicrosecond);

/// Box2D contacts over the actors of the kBench2Drive route at tick 300 (with the scenario).
void BM_SimContactsBench2Drive(benchmark::State& state) {
  static const Snapshot snapshot = RecordAtTick300(Bench2DriveParams(0));
  RunContacts(state, snapshot);
}
BENCHMARK(BM_SimContactsBench2Drive)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace loopbench
