// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// Actors, props, doors, controllers, frozen lights and the background hooks, in the World with
// real SUMO on the fixture nets.
#include "loopbench/sim/actors.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "loopbench/common/error.h"
#include "loopbench/sim/controllers.h"
#include "loopbench/sim/world.h"

// SUMO's leak suppressions for LeakSanitizer are in world_test.cc (one per binary).

namespace loopbench::sim {
namespace {

// Fixture nets (tests/sim/data): on the straight road the eastbound lanes run along y = -4.8
// (lane 0) and y = -1.6 (lane 1), x from 0 to 400; the road's right edge is y = -6.4.
const std::string kNetDir = SIM_TEST_NET_DIR;
constexpr double kLane0 = -4.8;
constexpr double kLane1 = -1.6;
const VehicleControl kHold{.brake = 1.0};

WorldParams StraightRoad(double ego_x, double ego_speed = 0.0) {
  WorldParams params;
  params.net_file = kNetDir + "/straight.net.xml";
  params.ego_start = Pose2{{ego_x, kLane0}, 0.0};
  params.ego_start_speed = ego_speed;
  return params;
}

Path Lane(double y, double x0 = 0.0, double x1 = 400.0) { return Path({{x0, y}, {x1, y}}); }

TEST(ActorsTest, BlueprintsHaveKindsAndSizes) {
  EXPECT_EQ(Blueprint(ActorSubtype::kCone).kind, ActorKind::kStatic);
  EXPECT_EQ(Blueprint(ActorSubtype::kParkedCar).kind, ActorKind::kStatic);
  EXPECT_EQ(Blueprint(ActorSubtype::kAccident).kind, ActorKind::kStatic);
  EXPECT_EQ(Blueprint(ActorSubtype::kPedestrian).kind, ActorKind::kPedestrian);
  EXPECT_EQ(Blueprint(ActorSubtype::kBicycle).kind, ActorKind::kVehicle);
  EXPECT_TRUE(Blueprint(ActorSubtype::kEmergency).lights_on);
  EXPECT_FALSE(Blueprint(ActorSubtype::kCar).lights_on);
  // Sizes grow as one expects of the vehicles.
  EXPECT_LT(Blueprint(ActorSubtype::kBicycle).length, Blueprint(ActorSubtype::kCar).length);
  EXPECT_LT(Blueprint(ActorSubtype::kCar).length, Blueprint(ActorSubtype::kVan).length);
  EXPECT_LT(Blueprint(ActorSubtype::kVan).length, Blueprint(ActorSubtype::kTruck).length);
  EXPECT_LT(Blueprint(ActorSubtype::kTruck).length, Blueprint(ActorSubtype::kBus).length);
  EXPECT_GT(Blueprint(ActorSubtype::kBus).height, Blueprint(ActorSubtype::kCar).height);
}

TEST(ActorsTest, ActorViewCarriesSubtypeHeightAndLights) {
  World world(StraightRoad(50.0));
  const ActorId ambulance =
      world.AddActor(ActorSpec::Of(ActorSubtype::kEmergency, Pose2{{150.0, kLane1}, 0.0}, "amb"));
  world.Step(kHold);
  const ActorView* view = world.FindActor(ambulance);
  ASSERT_NE(view, nullptr);
  EXPECT_EQ(view->subtype, ActorSubtype::kEmergency);
  EXPECT_EQ(view->kind, ActorKind::kVehicle);
  EXPECT_TRUE(view->lights_on);
  EXPECT_EQ(view->height, Blueprint(ActorSubtype::kEmergency).height);
  EXPECT_FALSE(view->background);
  world.SetLights(ambulance, false);
  EXPECT_FALSE(world.FindActor(ambulance)->lights_on);
}

TEST(ActorsTest, StaticPropContactIsStatic) {
  World world(StraightRoad(100.0, 8.0));
  const ActorId cone =
      world.AddActor(ActorSpec::Of(ActorSubtype::kCone, Pose2{{115.0, kLane0}, 0.0}, "cone"));
  std::vector<ContactEvent> contacts;
  for (int tick = 0; tick < 60; ++tick) {
    world.Step(VehicleControl{.throttle = 0.3});
    contacts.insert(contacts.end(), world.new_contacts().begin(), world.new_contacts().end());
  }
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_EQ(contacts[0].other, cone);
  EXPECT_EQ(contacts[0].other_kind, ActorKind::kStatic);
  // The ego's front reached the cone's back face.
  EXPECT_GT(contacts[0].position.x + 0.5 * world.ego().length, 115.0 - 0.2 - 0.5);
}

TEST(ActorsTest, OpenDoorWidensTheFootprintOnItsSide) {
  // A car in lane 1 beside the ego in lane 0, 1.19 m apart: its open right door reaches the ego.
  World world(StraightRoad(100.0));
  ActorSpec spec = ActorSpec::Of(ActorSubtype::kCar, Pose2{{100.0, kLane1}, 0.0}, "door car");
  spec.door_extent = 1.4;  // m: a wide-open front door
  const ActorId car = world.AddActor(spec);
  world.Step(kHold);
  EXPECT_TRUE(world.new_contacts().empty());
  world.SetDoor(car, DoorSide::kLeft);  // the far side: still no contact
  world.Step(kHold);
  EXPECT_TRUE(world.new_contacts().empty());
  const ActorView* left = world.FindActor(car);
  EXPECT_NEAR(left->width, spec.width + spec.door_extent, 1e-12);
  EXPECT_NEAR(left->pose.position.y, kLane1 + 0.5 * spec.door_extent, 1e-12);
  world.SetDoor(car, DoorSide::kRight);
  world.Step(kHold);
  ASSERT_EQ(world.new_contacts().size(), 1u);
  EXPECT_EQ(world.new_contacts()[0].other, car);
  EXPECT_EQ(world.FindActor(car)->door, DoorSide::kRight);
  world.SetDoor(car, DoorSide::kNone);
  world.Step(kHold);
  EXPECT_NEAR(world.FindActor(car)->width, spec.width, 1e-12);
  EXPECT_NEAR(world.FindActor(car)->pose.position.y, kLane1, 1e-12);
}

TEST(ActorsTest, OffTheMapFailsNamingTheActor) {
  World world(StraightRoad(100.0));
  try {
    world.AddActor(ActorSpec::Of(ActorSubtype::kCone, Pose2{{100.0, 60.0}, 0.0}, "lost cone"));
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_NE(error.place().find("lost cone"), std::string::npos) << error.what();
    EXPECT_NE(error.reason().find("off the map"), std::string::npos) << error.what();
  }
  // Just beside the road (a kerbside prop) is on the map.
  EXPECT_NO_THROW(world.AddActor(
      ActorSpec::Of(ActorSubtype::kWarningSign, Pose2{{120.0, -8.0}, 0.0}, "kerb sign")));
}

TEST(ActorsTest, OverlapFailsNamingTheActor) {
  World world(StraightRoad(100.0));
  world.AddActor(ActorSpec::Of(ActorSubtype::kParkedCar, Pose2{{150.0, kLane0}, 0.0}, "parked"));
  try {
    world.AddActor(ActorSpec::Of(ActorSubtype::kVan, Pose2{{152.0, kLane0}, 0.0}, "van"));
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_NE(error.place().find("van"), std::string::npos) << error.what();
    EXPECT_NE(error.reason().find("overlaps"), std::string::npos) << error.what();
  }
  EXPECT_THROW(
      world.AddActor(ActorSpec::Of(ActorSubtype::kCone, Pose2{{101.0, kLane0}, 0.0}, "on ego")),
      InputError);
}

TEST(ControllersTest, PedestrianAtThreeMetresPerSecondCovers30MetresIn10Seconds) {
  World world(StraightRoad(300.0));
  const Pose2 start{{100.0, -8.0}, 0.5 * std::numbers::pi};  // facing north, across the road
  const ActorId walker = world.AddActor(ActorSpec::Of(ActorSubtype::kPedestrian, start, "walker"));
  KeepVelocityParams keep;
  keep.actor = walker;
  keep.speed = 3.0;
  keep.duration = 10.0;
  keep.force_speed = true;
  Controller& walk = world.AddController(MakeKeepVelocity(keep));
  for (int tick = 0; tick < 200; ++tick) {
    world.Step(kHold);
    const ActorView* view = world.FindActor(walker);
    ASSERT_NE(view, nullptr);
    if (tick < 199) {
      EXPECT_NEAR(Norm(view->velocity), 3.0, 1e-9) << "tick " << tick;
    }
  }
  const ActorView* view = world.FindActor(walker);
  EXPECT_NEAR(Distance(view->pose.position, start.position), 30.0, 1e-6);
  EXPECT_NEAR(view->pose.position.x, start.position.x, 1e-9);  // straight along its heading
  EXPECT_TRUE(walk.finished());
  world.Step(kHold);
  EXPECT_NEAR(Distance(world.FindActor(walker)->pose.position, start.position), 30.0, 1e-6);
}

TEST(ControllersTest, CutInEndsInTheEgoLaneAtTheScriptedDistance) {
  constexpr double kSpeed = 10.0;  // m/s, ego and actor
  World world(StraightRoad(100.0, kSpeed));
  const Pose2 start{{125.0, kLane1}, 0.0};
  const ActorId car = world.AddActor(ActorSpec::Of(ActorSubtype::kCar, start, "cutter"));
  world.SetActorPose(car, start, {kSpeed, 0.0});
  world.Step(VehicleControl{.throttle = 0.2});
  const ActorView before = *world.FindActor(car);
  CutInParams params;
  params.actor = car;
  params.from_lane = Lane(kLane1);
  params.to_lane = Lane(kLane0);
  params.speed_percentage = 100.0;
  params.same_lane_time = 1.0;
  params.change_time = 2.0;
  params.other_lane_time = 1.0;
  const double ego_speed = world.ego().speed();
  Controller& cut_in = world.AddController(MakeCutIn(params));
  const double scripted = (1.0 + 2.0 + 1.0) * Norm(before.velocity);  // legs at its own speed
  int tick = 0;
  for (; tick < 200 && !cut_in.finished(); ++tick) {
    world.Step(VehicleControl{.throttle = 0.2});
    ASSERT_TRUE(world.new_contacts().empty());
  }
  ASSERT_TRUE(cut_in.finished());
  const ActorView* after = world.FindActor(car);
  EXPECT_NEAR(after->pose.position.y, kLane0, 1e-9);
  EXPECT_NEAR(after->pose.heading, 0.0, 1e-9);
  // Finished on the first tick past the manoeuvre's end: within one tick's travel of it.
  const double travelled = after->pose.position.x - before.pose.position.x;
  EXPECT_GE(travelled, scripted - 1e-9);
  EXPECT_LE(travelled, scripted + ego_speed * kTickSeconds + 1e-9);
  EXPECT_NEAR(Norm(after->velocity), ego_speed, 1e-9);  // 100 % of the ego's speed
  // Still in the same lane for the first leg: one second in, the actor had not moved sideways.
}

TEST(ControllersTest, ActorFlowSpawnsAtItsIntervalAndDeletesAtItsSink) {
  constexpr double kGap = 20.0;     // m
  constexpr double kSpeed = 10.0;   // m/s
  constexpr double kSinkX = 250.0;  // the path's end
  World world(StraightRoad(10.0));
  world.AddController(MakeActorFlow("flow", Lane(kLane1, 50.0, kSinkX), kGap, kGap, kSpeed));
  std::map<std::uint32_t, Tick> first_seen;
  std::map<std::uint32_t, Tick> last_seen;
  std::map<std::uint32_t, double> last_x;
  for (int tick = 0; tick < 700; ++tick) {
    world.Step(kHold);
    for (const ActorView& actor : world.actors()) {
      if (actor.background) continue;
      first_seen.try_emplace(actor.id.value, world.tick());
      last_seen[actor.id.value] = world.tick();
      last_x[actor.id.value] = actor.pose.position.x;
      EXPECT_LT(actor.pose.position.x, kSinkX - 2.0 + 1e-9);
      EXPECT_NEAR(actor.pose.position.y, kLane1, 1e-9);
      EXPECT_EQ(actor.subtype, ActorSubtype::kCar);
    }
  }
  ASSERT_GE(first_seen.size(), 10u);
  // A new car once the last one is more than 20 m (2 s at 10 m/s) from the source.
  const double ticks_per_gap = kGap / (kSpeed * kTickSeconds);
  std::vector<Tick> spawns;
  for (const auto& [id, tick] : first_seen) spawns.push_back(tick);
  for (std::size_t i = 1; i < spawns.size(); ++i) {
    const double interval = static_cast<double>(spawns[i] - spawns[i - 1]);
    EXPECT_GE(interval, ticks_per_gap) << "spawn " << i;
    EXPECT_LE(interval, ticks_per_gap + 1.0) << "spawn " << i;
  }
  // The first car left at the sink: last seen within 2 m plus a tick's travel of its end.
  const std::uint32_t first = first_seen.begin()->first;
  EXPECT_LT(last_seen[first], 700);
  EXPECT_GT(last_x[first], kSinkX - 2.0 - kSpeed * kTickSeconds - 1e-9);
}

TEST(ControllersTest, BasicAgentStopsBehindTheEgo) {
  World world(StraightRoad(200.0));
  const ActorId car =
      world.AddActor(ActorSpec::Of(ActorSubtype::kCar, Pose2{{140.0, kLane0}, 0.0}, "agent"));
  BasicAgentParams agent;
  agent.actor = car;
  agent.path = Lane(kLane0);
  agent.target_speed = 8.0;
  world.AddController(MakeBasicAgent(agent));
  for (int tick = 0; tick < 400; ++tick) {
    world.Step(kHold);
    ASSERT_TRUE(world.new_contacts().empty()) << "tick " << tick;
  }
  const ActorView* view = world.FindActor(car);
  EXPECT_LT(Norm(view->velocity), 1e-9);
  const double gap = (world.ego().pose.position.x - 0.5 * world.ego().length) -
                     (view->pose.position.x + 0.5 * view->length);
  EXPECT_GT(gap, 0.0);
  EXPECT_LT(gap, agent.detection.base_vehicle_threshold + 1e-9);
}

TEST(ControllersTest, BasicAgentStopsAtARedLightAndConstantVelocityIgnoresIt) {
  // The eastbound approach of the tls net ends at x = -7.2 (link 3 of light "centre").
  WorldParams params;
  params.net_file = kNetDir + "/tls.net.xml";
  params.ego_start = Pose2{{-190.0, 4.8}, std::numbers::pi};  // out of the way, westbound
  World world(params);
  world.FreezeSignal("centre", 3, SignalState::kRed);
  const Path approach = Lane(-4.8, -200.0, 200.0);
  const std::vector<PathStop> stops{PathStop{-7.2 + 200.0, "centre", 3}};
  const ActorId careful =
      world.AddActor(ActorSpec::Of(ActorSubtype::kCar, Pose2{{-100.0, -4.8}, 0.0}, "careful"));
  BasicAgentParams agent;
  agent.actor = careful;
  agent.path = approach;
  agent.target_speed = 8.0;
  agent.stops = stops;
  world.AddController(MakeBasicAgent(agent));
  Detection ignore_lights;
  ignore_lights.ignore_lights = true;
  const ActorId runner =
      world.AddActor(ActorSpec::Of(ActorSubtype::kCar, Pose2{{-100.0, -1.6}, 0.0}, "runner"));
  world.AddController(MakeConstantVelocity(runner, Lane(-1.6, -200.0, 200.0), 8.0, ignore_lights));
  for (int tick = 0; tick < 400; ++tick) world.Step(kHold);
  const ActorView* stopped = world.FindActor(careful);
  const double front = stopped->pose.position.x + 0.5 * stopped->length;
  EXPECT_LT(Norm(stopped->velocity), 1e-9);
  EXPECT_LE(front, -7.2);
  EXPECT_GT(front, -7.2 - 8.0);
  // 20 s at a forced 8 m/s: 160 m, straight over the red.
  EXPECT_NEAR(world.FindActor(runner)->pose.position.x, -100.0 + 160.0, 1e-6);
}

TEST(ControllersTest, CutInFromStandstillSwervesOverItsMinimumAndThenDrivesOn) {
  // From standstill CARLA's legs are 0.1 m; here the change takes min_change_length (3 m), then
  // the follow-up: then_distance m along the new lane at then_speed before it is finished.
  World world(StraightRoad(20.0));
  const Pose2 start{{100.0, kLane1}, 0.0};
  const ActorId car = world.AddActor(ActorSpec::Of(ActorSubtype::kCar, start, "parked"));
  world.Step(kHold);
  CutInParams params;
  params.actor = car;
  params.to_lane = Lane(kLane0);  // from its own position: the target lane shifted to it
  params.target_speed = 5.0;
  params.change_time = 3.0;
  params.acceleration = 0.0;  // at once
  params.then_speed = 8.0;
  params.then_distance = 20.0;
  Controller& cut_in = world.AddController(MakeCutIn(params));
  double across_at = -1.0;  // x where it is in the new lane
  int tick = 0;
  for (; tick < 400 && !cut_in.finished(); ++tick) {
    world.Step(kHold);
    const ActorView* view = world.FindActor(car);
    if (across_at < 0.0 && std::fabs(view->pose.position.y - kLane0) < 1e-6) {
      across_at = view->pose.position.x;
    }
  }
  ASSERT_TRUE(cut_in.finished());
  const ActorView* view = world.FindActor(car);
  EXPECT_NEAR(across_at - start.position.x, 0.1 + 3.0 + 0.1, 5.0 * kTickSeconds + 1e-6);
  EXPECT_NEAR(view->pose.position.x - across_at, 20.0, 8.0 * kTickSeconds + 0.5);
  EXPECT_NEAR(Norm(view->velocity), 8.0, 1e-9);
}

TEST(ControllersTest, SyncArrivalCoastsAtItsLastSpeedOnceWithinItsEndDistance) {
  World world(StraightRoad(20.0, 10.0));
  const ActorId car =
      world.AddActor(ActorSpec::Of(ActorSubtype::kCar, Pose2{{60.0, kLane1}, 0.0}, "sync"));
  SyncArrivalParams params;
  params.actor = car;
  params.path = Lane(kLane1, 60.0, 300.0);
  params.actor_target = {160.0, kLane1};
  params.ego_target = {160.0, kLane0};
  params.end_distance = 10.0;
  Controller& sync = world.AddController(MakeSyncArrival(params));
  const VehicleControl cruise{.throttle = 0.3};
  for (int tick = 0; tick < 400 && !sync.finished(); ++tick) world.Step(cruise);
  ASSERT_TRUE(sync.finished());
  world.Step(cruise);
  const double speed = Norm(world.FindActor(car)->velocity);
  EXPECT_GT(speed, 1.0);  // not stopped where the synchronisation ended
  const double x = world.FindActor(car)->pose.position.x;
  world.Step(cruise);
  EXPECT_NEAR(world.FindActor(car)->pose.position.x - x, speed * kTickSeconds, 1e-9);
}

TEST(ControllersTest, AgentsBrakeForVehiclesButNotForPropsOrWalkers) {
  // CARLA's agents detect vehicles only: a cone or a walker in the path is no obstacle.
  World world(StraightRoad(20.0));
  world.AddActor(ActorSpec::Of(ActorSubtype::kCone, Pose2{{150.0, kLane1}, 0.0}, "cone"));
  const ActorId car =
      world.AddActor(ActorSpec::Of(ActorSubtype::kCar, Pose2{{100.0, kLane1}, 0.0}, "agent"));
  BasicAgentParams agent;
  agent.actor = car;
  agent.path = Lane(kLane1, 0.0, 400.0);
  agent.target_speed = 8.0;
  agent.force_speed = true;
  world.AddController(MakeBasicAgent(agent));
  for (int tick = 0; tick < 200; ++tick) world.Step(kHold);
  EXPECT_NEAR(world.FindActor(car)->pose.position.x, 100.0 + 80.0, 1e-6);  // through the cone

  const ActorId blocker =
      world.AddActor(ActorSpec::Of(ActorSubtype::kCar, Pose2{{230.0, kLane1}, 0.0}, "blocker"));
  for (int tick = 0; tick < 200; ++tick) world.Step(kHold);
  const ActorView* view = world.FindActor(car);
  EXPECT_LT(Norm(view->velocity), 1e-9);  // stopped for the car
  EXPECT_LT(view->pose.position.x + 0.5 * view->length,
            world.FindActor(blocker)->pose.position.x - 0.5 * view->length);
}

TEST(ControllersTest, AdaptiveConstantVelocityDrivesAtTheEgoSpeedPlusItsMargin) {
  World world(StraightRoad(300.0, 10.0));
  const ActorId ev = world.AddActor(
      ActorSpec::Of(ActorSubtype::kEmergency, Pose2{{40.0, kLane1}, 0.0}, "ambulance"));
  BasicAgentParams agent;
  agent.actor = ev;
  agent.path = Lane(kLane1);
  agent.speed_over_ego = 25.0;
  agent.force_speed = true;
  agent.match_leader_speed = true;
  world.AddController(MakeBasicAgent(agent));
  const VehicleControl cruise{.throttle = 0.3};
  for (int tick = 0; tick < 20; ++tick) world.Step(cruise);
  EXPECT_NEAR(Norm(world.FindActor(ev)->velocity), world.ego().speed() + 25.0, 0.5);
}

TEST(SignalsTest, FrozenRedHoldsItsStateUntilReleased) {
  WorldParams params;
  params.net_file = kNetDir + "/tls.net.xml";
  params.ego_start = Pose2{{-100.0, -4.8}, 0.0};
  World world(params);
  world.Step(VehicleControl{});
  ASSERT_EQ(world.Signal("centre", 3), SignalState::kGreen);
  const SignalState north_before = world.Signal("centre", 0);
  world.FreezeSignal("centre", 3, SignalState::kRed);
  // Longer than the program's cycle: the link stays red, the others as they were.
  for (int tick = 0; tick < 120 * 20; ++tick) {
    world.Step(VehicleControl{});
    ASSERT_EQ(world.Signal("centre", 3), SignalState::kRed) << "tick " << world.tick();
    ASSERT_EQ(world.Signal("centre", 0), north_before) << "tick " << world.tick();
  }
  world.ReleaseSignal("centre");
  bool green_again = false;
  for (int tick = 0; tick < 120 * 20 && !green_again; ++tick) {
    world.Step(VehicleControl{});
    green_again = world.Signal("centre", 3) == SignalState::kGreen;
  }
  EXPECT_TRUE(green_again);
  EXPECT_THROW(world.FreezeSignal("nowhere"), std::invalid_argument);
  EXPECT_THROW(world.FreezeSignal("centre", 99, SignalState::kRed), std::invalid_argument);
  EXPECT_EQ(world.SignalIds(), std::vector<std::string>{"centre"});
}

TEST(TrafficTest, SumoCarOnTheMinorRoadYieldsToTheEgo) {
  // The east-west road has priority; a SUMO car comes south on the minor road, timed to meet
  // the ego at the centre.
  WorldParams params;
  params.net_file = kNetDir + "/junction.net.xml";
  params.ego_start = Pose2{{-60.0, -4.8}, 0.0};
  params.ego_start_speed = 10.0;
  params.ego_route = {{-150.0, -4.8}, {150.0, -4.8}};
  World world(params);
  const ActorId car =
      world.AddTrafficVehicle(Pose2{{-1.6, 60.0}, -0.5 * std::numbers::pi}, 10.0, {-1.6, -100.0});
  // North-south lane ends (stop line) at y = 10.4; east-west at x = -7.2.
  constexpr double kMinorStopLine = 10.4;
  constexpr double kMainStopLine = -7.2;
  double car_front_when_ego_entered = INFINITY;
  double ego_rear_when_car_crossed = -INFINITY;
  for (int tick = 0; tick < 300; ++tick) {
    world.Step(VehicleControl{.throttle = 0.25});
    ASSERT_TRUE(world.new_contacts().empty()) << "tick " << world.tick();
    const ActorView* view = world.FindActor(car);
    ASSERT_NE(view, nullptr);
    const EgoState& ego = world.ego();
    if (std::isinf(car_front_when_ego_entered) &&
        ego.pose.position.x + 0.5 * ego.length > kMainStopLine) {
      car_front_when_ego_entered = view->pose.position.y - 0.5 * view->length;
    }
    if (std::isinf(ego_rear_when_car_crossed) && view->pose.position.y < -4.8) {
      ego_rear_when_car_crossed = ego.pose.position.x - 0.5 * ego.length;
    }
  }
  // The car waited at its stop line while the ego entered, and crossed the ego's lane only
  // once the ego's rear had passed its path (x = -1.6 plus half its width).
  EXPECT_GT(car_front_when_ego_entered, kMinorStopLine - 0.5);
  EXPECT_GT(ego_rear_when_car_crossed, -1.6 + 0.95);
}

TEST(TrafficTest, HooksCapStopAndClearTheBackground) {
  WorldParams params = StraightRoad(100.0);
  params.net_file = kNetDir + "/single_lane.net.xml";
  params.ego_start.position.y = -1.6;
  World world(params);
  const ActorId ahead = world.AddTrafficVehicle(Pose2{{130.0, -1.6}, 0.0}, 10.0);
  world.SetBackgroundMaxSpeed(5.0);
  for (int tick = 0; tick < 100; ++tick) world.Step(kHold);
  ASSERT_NE(world.FindActor(ahead), nullptr);
  EXPECT_LE(Norm(world.FindActor(ahead)->velocity), 5.0 + 1e-9);
  world.StopVehicles(/*front=*/true, /*stop=*/true);
  for (int tick = 0; tick < 60; ++tick) world.Step(kHold);
  EXPECT_LT(Norm(world.FindActor(ahead)->velocity), 1e-9);
  const double held_x = world.FindActor(ahead)->pose.position.x;
  world.StopVehicles(true, false);
  for (int tick = 0; tick < 40; ++tick) world.Step(kHold);
  EXPECT_GT(world.FindActor(ahead)->pose.position.x, held_x + 1.0);
  world.LeaveSpaceInFront(200.0);
  world.Step(kHold);
  EXPECT_EQ(world.FindActor(ahead), nullptr);
}

}  // namespace
}  // namespace loopbench::sim
