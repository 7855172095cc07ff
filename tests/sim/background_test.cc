// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
//
// The kBench2Drive background mode (BackgroundActivity's density near the ego), parked cars in
// parking slots, SUMO pedestrians on sidewalks and crossings, and flows braking for actors.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "loopbench/sim/world.h"

namespace loopbench::sim {
namespace {

const std::string kNetDir = SIM_TEST_NET_DIR;
// Straight road (tests/sim/data/straight.*): eastbound lanes at y = -4.8 (lane 0) and -1.6
// (lane 1), westbound at +1.6 and +4.8, x from 0 to 400. Lanes are 3.2 m wide.
constexpr double kLane0 = -4.8;
constexpr double kLane1 = -1.6;

// BackgroundActivity's radii around the ego, m (scenario-catalogue.md 1.4).
double RadiusMax(double ego_speed) { return 45.0 + 1.7 * ego_speed; }

std::vector<Vec2> EastboundRoute(double y) {
  std::vector<Vec2> route;
  for (double x = 0.0; x <= 400.0; x += 5.0) route.push_back({x, y});
  return route;
}

WorldParams DensityOnStraightRoad(double ego_x) {
  WorldParams params;
  params.net_file = kNetDir + "/straight.net.xml";
  params.seed = 11;
  params.ego_start = Pose2{{ego_x, kLane0}, 0.0};
  params.ego_route = EastboundRoute(kLane0);
  params.background_mode = BackgroundMode::kBench2Drive;
  params.background_vehicles = 30;  // ignored in this mode
  return params;
}

// Holds about `speed` m/s straight ahead.
VehicleControl Cruise(const World& world, double speed) {
  const double now = world.ego().speed();
  return VehicleControl{
      .steer = 0.0, .throttle = now < speed ? 0.6 : 0.0, .brake = now > speed + 0.5 ? 0.3 : 0.0};
}

struct LaneCount {
  int ahead{0};
  int behind{0};
};

// Background vehicles on the eastbound lanes, ahead and behind the ego (box centres), within
// the windows of the rule.
std::map<int, LaneCount> CountRoadCars(const World& world, double* farthest_ahead) {
  std::map<int, LaneCount> counts{{0, {}}, {1, {}}};
  const double ego_x = world.ego().pose.position.x;
  const double r_max = RadiusMax(world.ego().speed());
  *farthest_ahead = 0.0;
  for (const ActorView& actor : world.actors()) {
    if (!actor.background || actor.kind != ActorKind::kVehicle || actor.pose.position.y > 0.0)
      continue;
    const int lane = actor.pose.position.y < -3.2 ? 0 : 1;
    const double dx = actor.pose.position.x - ego_x;
    if (dx > 0.0 && dx < r_max + 40.0) {
      ++counts[lane].ahead;
      *farthest_ahead = std::max(*farthest_ahead, dx);
    } else if (dx <= 0.0 && dx > -(r_max + 30.0)) {
      ++counts[lane].behind;
    }
  }
  return counts;
}

TEST(BackgroundTest, DensityKeepsTwoCarsAheadAndTwoBehindInEachLaneWhileTheEgoDrives) {
  World world(DensityOnStraightRoad(40.0));
  int samples = 0;
  int full = 0;
  bool opposite_seen = false;
  for (int tick = 0; tick < 900 && world.ego().pose.position.x < 250.0; ++tick) {
    world.Step(Cruise(world, 8.0));
    if (tick < 60 || tick % 10 != 0) continue;
    double farthest = 0.0;
    const std::map<int, LaneCount> counts = CountRoadCars(world, &farthest);
    ++samples;
    bool all_two = true;
    for (const auto& [lane, count] : counts) {
      EXPECT_LE(count.ahead, 2) << "lane " << lane << " tick " << tick;
      EXPECT_LE(count.behind, 2) << "lane " << lane << " tick " << tick;
      all_two = all_two && count.ahead == 2 && count.behind == 2;
    }
    full += all_two ? 1 : 0;
    // Cars ahead wait for the ego: none runs away beyond r_max (plus a car and the update lag).
    EXPECT_LE(farthest, RadiusMax(world.ego().speed()) + 25.0) << "tick " << tick;
    const double ego_x = world.ego().pose.position.x;
    for (const ActorView& actor : world.actors()) {
      if (!actor.background || actor.pose.position.y < 0.0) continue;
      const double dx = actor.pose.position.x - ego_x;
      if (dx > 0.0 && dx < 95.0) opposite_seen = true;
      // Opposite cars are removed 80 m behind the ego (checked every 0.2 s).
      EXPECT_GT(dx, -95.0) << "westbound car " << actor.id.value << " tick " << tick;
    }
  }
  EXPECT_GT(world.ego().pose.position.x, 200.0);
  ASSERT_GT(samples, 30);
  EXPECT_GE(full, samples * 8 / 10) << full << " of " << samples << " samples had 2 + 2 per lane";
  EXPECT_TRUE(opposite_seen);
}

TEST(BackgroundTest, DensityHooksLeaveSpaceAndCloseALane) {
  World world(DensityOnStraightRoad(60.0));
  for (int tick = 0; tick < 100; ++tick) world.Step(VehicleControl{.brake = 1.0});
  const double ego_x = world.ego().pose.position.x;
  world.LeaveSpaceInFront(60.0);
  world.CloseLaneToBackground("eastbound_1", true);
  for (int tick = 0; tick < 200; ++tick) {
    world.Step(VehicleControl{.brake = 1.0});
    for (const ActorView& actor : world.actors()) {
      if (!actor.background || actor.pose.position.y > 0.0) continue;
      const double rear_gap = actor.pose.position.x - 0.5 * actor.length - ego_x - 2.5;
      if (std::abs(actor.pose.position.y - kLane0) < 1.0 && actor.pose.position.x > ego_x) {
        EXPECT_GE(rear_gap, 60.0) << "ego-lane car " << actor.id.value;
      }
      EXPECT_GT(std::abs(actor.pose.position.y - kLane1), 1.0)
          << "car " << actor.id.value << " in the closed lane";
    }
  }
  // Reopened, the lane gets its cars ahead back.
  world.CloseLaneToBackground("eastbound_1", false);
  for (int tick = 0; tick < 40; ++tick) world.Step(VehicleControl{.brake = 1.0});
  double farthest = 0.0;
  EXPECT_EQ(CountRoadCars(world, &farthest)[1].ahead, 2);
}

TEST(BackgroundTest, ExtendRoadExitKeepsTheCarsAheadThatMuchFurther) {
  // The ego stands: without the hook its road cars ahead wait between r_min = 30 m and
  // r_max = 45 m; with extend_road_exit 80 m they drive on to between 110 and 125 m.
  constexpr double kSpace = 80.0;
  World world(DensityOnStraightRoad(60.0));
  world.ExtendRoadExit(kSpace);
  const double ego_x = world.ego().pose.position.x;
  int ahead = 0;
  for (int tick = 0; tick < 600; ++tick) world.Step(VehicleControl{.brake = 1.0});
  for (const ActorView& actor : world.actors()) {
    if (!actor.background || actor.kind != ActorKind::kVehicle || actor.pose.position.y > 0.0) {
      continue;
    }
    const double dx = actor.pose.position.x - ego_x;
    if (dx <= 0.0) continue;
    ++ahead;
    EXPECT_GT(dx, 30.0 + kSpace - 15.0) << "car " << actor.id.value << " ahead";
    EXPECT_LT(dx, RadiusMax(0.0) + kSpace + 25.0) << "car " << actor.id.value << " ahead";
  }
  EXPECT_GE(ahead, 2);
}

TEST(BackgroundTest, JunctionEntrySourcesStartWhenTheEgoNearsAJunction) {
  WorldParams params;
  params.net_file = kNetDir + "/junction.net.xml";
  params.seed = 5;
  params.ego_start = Pose2{{-150.0, -4.8}, 0.0};
  for (double x = -200.0; x <= 200.0; x += 5.0) params.ego_route.push_back({x, -4.8});
  params.background_mode = BackgroundMode::kBench2Drive;
  World world(params);
  bool entries_seen = false;
  for (int tick = 0; tick < 1200 && world.ego().pose.position.x < -10.0; ++tick) {
    world.Step(Cruise(world, 6.0));
    const Vec2 ego = world.ego().pose.position;
    // Detection distance to the junction's edge (7.2 m before the centre on this net).
    const bool near = -7.2 - (ego.x + 2.45) < 30.0 + 1.5 * world.ego().speed() + 2.0;
    int on_minor = 0;
    for (const ActorView& actor : world.actors()) {
      // north_in runs south at x = -1.6 (y > 0), south_in north at x = +1.6 (y < 0).
      const Vec2 p = actor.pose.position;
      if (actor.background && std::abs(std::abs(p.x) - 1.6) < 1.0 && std::abs(p.y) > 8.0) {
        ++on_minor;
      }
    }
    if (!near) {
      EXPECT_EQ(on_minor, 0) << "entry traffic before the ego nears, tick " << tick;
    }
    // Two sources (one lane each), at most 6 cars each.
    EXPECT_LE(on_minor, 12);
    entries_seen = entries_seen || on_minor > 0;
  }
  EXPECT_TRUE(entries_seen);
}

TEST(BackgroundTest, ParkedCarsFillTheSlotsNearTheRouteAndNeverMove) {
  WorldParams params = DensityOnStraightRoad(20.0);
  params.background_mode = BackgroundMode::kRandom;
  params.background_vehicles = 0;
  // Slots beside the eastbound road (its edge is at y = -6.4), and one 150 m off the route.
  for (double x = 60.0; x <= 120.0; x += 6.0) params.parking_slots.push_back({{x, -7.6}, 0.0});
  params.parking_slots.push_back({{200.0, -150.0}, 0.0});
  World world(params);
  world.Step(VehicleControl{.brake = 1.0});
  auto parked = [&] {
    std::map<double, ActorView> by_x;
    for (const ActorView& actor : world.actors()) {
      if (actor.subtype == ActorSubtype::kParkedCar) by_x[actor.pose.position.x] = actor;
    }
    return by_x;
  };
  std::map<double, ActorView> first = parked();
  ASSERT_EQ(first.size(), 11u);
  for (const auto& [x, actor] : first) {
    EXPECT_EQ(actor.kind, ActorKind::kStatic);
    EXPECT_DOUBLE_EQ(actor.pose.position.y, -7.6);
    EXPECT_DOUBLE_EQ(actor.pose.heading, 0.0);
  }
  // A scenario actor at x = 90 takes the slots within 10 m (84, 90, 96).
  world.AddActor(ActorSpec::Of(ActorSubtype::kCar, Pose2{{90.0, -7.6}, 0.0}, "scenario car"));
  for (int tick = 0; tick < 200; ++tick) {
    world.Step(Cruise(world, 5.0));
    const std::map<double, ActorView> now = parked();
    ASSERT_EQ(now.size(), 8u) << "tick " << tick;
    for (const auto& [x, actor] : now) {
      ASSERT_EQ(first.count(x), 1u);
      EXPECT_EQ(actor.id, first.at(x).id);
      EXPECT_DOUBLE_EQ(actor.pose.position.y, -7.6);
      EXPECT_EQ(actor.velocity.x, 0.0);
      EXPECT_TRUE(std::abs(x - 90.0) > 10.0) << x;
    }
  }
}

TEST(BackgroundTest, PedestriansWalkOnSidewalksAndCrossings) {
  WorldParams params;
  params.net_file = kNetDir + "/sidewalks.net.xml";
  params.seed = 3;
  // West arm: driving lanes 1 and 2 at y = -4.8 and -1.6; sidewalks (lane 0, 2 m) from
  // |y| = 6.4 to 8.4 on the east-west roads and |x| = 3.2 to 5.2 on the north-south ones.
  params.ego_start = Pose2{{-20.0, -4.8}, 0.0};
  params.background_pedestrians = 8;
  World world(params);
  std::size_t most = 0;
  bool crossed = false;
  for (int tick = 0; tick < 1600; ++tick) {
    world.Step(VehicleControl{.brake = 1.0});
    std::size_t walking = 0;
    for (const ActorView& actor : world.actors()) {
      if (actor.kind != ActorKind::kPedestrian) continue;
      ++walking;
      EXPECT_TRUE(actor.background);
      const Vec2 p = actor.pose.position;
      const bool in_junction = std::abs(p.x) < 14.0 && std::abs(p.y) < 14.0;
      const bool on_east_west_sidewalk = std::abs(std::abs(p.y) - 7.4) < 1.6;
      const bool on_north_south_sidewalk = std::abs(std::abs(p.x) - 4.2) < 1.6;
      EXPECT_TRUE(in_junction || on_east_west_sidewalk || on_north_south_sidewalk)
          << "pedestrian " << actor.id.value << " at " << p.x << ", " << p.y << " tick " << tick;
      // On the carriageway at a junction mouth (the crossings lie there).
      if ((std::abs(p.y) < 6.0 && std::abs(p.x) > 3.4 && std::abs(p.x) < 14.0) ||
          (std::abs(p.x) < 2.8 && std::abs(p.y) > 6.8 && std::abs(p.y) < 14.0)) {
        crossed = true;
      }
    }
    most = std::max(most, walking);
  }
  EXPECT_GT(most, 0u);
  EXPECT_LE(most, 8u);
  EXPECT_TRUE(crossed) << "no pedestrian used a crossing";
}

TEST(BackgroundTest, FlowCarStopsBehindAStoppedScriptedActorWithoutContact) {
  WorldParams params;
  params.net_file = kNetDir + "/straight.net.xml";
  params.ego_start = Pose2{{10.0, kLane0}, 0.0};
  World world(params);
  const ActorId blocker =
      world.AddActor(ActorSpec::Of(ActorSubtype::kCar, Pose2{{150.0, kLane1}, 0.0}, "blocker"));
  std::vector<Pose2> lane;
  for (double x = 40.0; x <= 390.0; x += 10.0) lane.push_back({{x, kLane1}, 0.0});
  world.AddController(MakeOppositeActorFlow("flow", Path::FromPoses(lane), 20.0, 30.0, 8.0));
  const ActorView* stopped = nullptr;
  for (int tick = 0; tick < 600; ++tick) {
    world.Step(VehicleControl{.brake = 1.0});
    const ActorView& b = *world.FindActor(blocker);
    for (const ActorView& actor : world.actors()) {
      if (actor.id == blocker || actor.background || actor.kind != ActorKind::kVehicle) continue;
      if (actor.pose.position.x > b.pose.position.x) continue;
      const double gap =
          b.pose.position.x - 0.5 * b.length - actor.pose.position.x - 0.5 * actor.length;
      ASSERT_GT(gap, 0.0) << "flow car " << actor.id.value << " ran into the blocker";
    }
  }
  for (const ActorView& actor : world.actors()) {
    if (actor.id == blocker || actor.background || actor.kind != ActorKind::kVehicle) continue;
    if (stopped == nullptr || actor.pose.position.x > stopped->pose.position.x) stopped = &actor;
  }
  ASSERT_NE(stopped, nullptr);
  const ActorView& b = *world.FindActor(blocker);
  const double gap =
      b.pose.position.x - 0.5 * b.length - stopped->pose.position.x - 0.5 * stopped->length;
  EXPECT_LT(Norm(stopped->velocity), 0.1);
  EXPECT_LT(gap, 10.0);
  EXPECT_TRUE(world.new_contacts().empty());
}

// FNV-1a over every actor's id and pose each tick.
std::vector<std::uint64_t> RunDensity(std::uint64_t seed, std::size_t* most_actors) {
  WorldParams params;
  params.net_file = kNetDir + "/sidewalks.net.xml";
  params.seed = seed;
  params.ego_start = Pose2{{-120.0, -4.8}, 0.0};
  for (double x = -200.0; x <= 200.0; x += 5.0) params.ego_route.push_back({x, -4.8});
  params.background_mode = BackgroundMode::kBench2Drive;
  params.background_pedestrians = 6;
  World world(params);
  std::vector<std::uint64_t> hashes;
  *most_actors = 0;
  auto mix = [](std::uint64_t hash, double value) {
    unsigned char bytes[sizeof value];
    std::memcpy(bytes, &value, sizeof value);
    for (const unsigned char b : bytes) hash = (hash ^ b) * 0x100000001B3ULL;
    return hash;
  };
  for (int tick = 0; tick < 500; ++tick) {
    world.Step(Cruise(world, 7.0));
    std::uint64_t hash = 0xCBF29CE484222325ULL;
    hash = mix(hash, world.ego().pose.position.x);
    for (const ActorView& actor : world.actors()) {
      hash = mix(hash, static_cast<double>(actor.id.value));
      hash = mix(hash, actor.pose.position.x);
      hash = mix(hash, actor.pose.position.y);
      hash = mix(hash, actor.pose.heading);
    }
    hashes.push_back(hash);
    *most_actors = std::max(*most_actors, world.actors().size());
  }
  return hashes;
}

TEST(BackgroundTest, DensityAndPedestriansAreBitIdenticalForOneSeed) {
  std::size_t most_a = 0, most_b = 0, most_c = 0;
  const std::vector<std::uint64_t> a = RunDensity(21, &most_a);
  const std::vector<std::uint64_t> b = RunDensity(21, &most_b);
  const std::vector<std::uint64_t> c = RunDensity(22, &most_c);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  EXPECT_GE(most_a, 8u);  // road cars, opposite cars and pedestrians
}

}  // namespace
}  // namespace loopbench::sim
