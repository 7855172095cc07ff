// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include "loopbench/sim/world.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

// Under LeakSanitizer: SUMO's XML parser (xerces, with ICU) keeps allocations past
// Simulation::close(). They are SUMO's, not ours.
extern "C" const char* __lsan_default_suppressions() { return "leak:libxerces-c\nleak:libicuuc\n"; }

namespace loopbench::sim {
namespace {

// Fixture nets (tests/sim/data, built by netconvert). On the straight road the eastbound
// lanes run along y = -4.8 (lane 0) and y = -1.6 (lane 1), x from 0 to 400.
const std::string kNetDir = SIM_TEST_NET_DIR;
constexpr double kEastboundLane0 = -4.8;
constexpr double kEastboundLane1 = -1.6;
// The single-lane variant's eastbound lane.
constexpr double kSingleLane = -1.6;

WorldParams StraightRoad(double ego_x) {
  WorldParams params;
  params.net_file = kNetDir + "/straight.net.xml";
  params.ego_start = Pose2{{ego_x, kEastboundLane0}, 0.0};
  return params;
}

// FNV-1a over the bytes of the values: bit-identical states hash the same.
class Hasher {
 public:
  void Add(double value) {
    unsigned char bytes[sizeof value];
    std::memcpy(bytes, &value, sizeof value);
    for (const unsigned char b : bytes) Mix(b);
  }
  void Add(std::uint32_t value) {
    for (int i = 0; i < 4; ++i) Mix(static_cast<unsigned char>(value >> (8 * i)));
  }
  void Add(const Pose2& pose) {
    Add(pose.position.x);
    Add(pose.position.y);
    Add(pose.heading);
  }
  std::uint64_t value() const { return hash_; }

 private:
  void Mix(unsigned char b) {
    hash_ ^= b;
    hash_ *= 0x100000001B3ULL;
  }
  std::uint64_t hash_{0xCBF29CE484222325ULL};
};

TEST(WorldTest, FollowerOvertakesAStoppedEgoWhenTheNextLaneIsFree) {
  World world(StraightRoad(300.0));
  const ActorId follower = world.AddTrafficVehicle(Pose2{{150.0, kEastboundLane0}, 0.0}, 13.0);
  bool passed = false;
  for (int tick = 0; tick < 400 && !passed; ++tick) {
    world.Step(VehicleControl{.brake = 1.0});
    ASSERT_TRUE(world.new_contacts().empty()) << "tick " << world.tick();
    for (const ActorView& actor : world.actors()) {
      if (actor.id == follower && actor.pose.position.x > 310.0) {
        passed = true;
        EXPECT_NEAR(actor.pose.position.y, kEastboundLane1, 0.01);
      }
    }
  }
  EXPECT_TRUE(passed);
}

TEST(WorldTest, FollowerStopsBehindAStoppedEgo) {
  WorldParams params = StraightRoad(300.0);
  params.net_file = kNetDir + "/single_lane.net.xml";
  params.ego_start.position.y = kSingleLane;
  World world(params);
  const ActorId follower = world.AddTrafficVehicle(Pose2{{150.0, kSingleLane}, 0.0}, 13.0);
  const VehicleControl hold{.brake = 1.0};
  bool seen = false;
  for (int tick = 0; tick < 600; ++tick) {
    world.Step(hold);
    ASSERT_TRUE(world.new_contacts().empty()) << "tick " << world.tick();
    for (const ActorView& actor : world.actors()) seen = seen || actor.id == follower;
  }
  ASSERT_TRUE(seen);
  ASSERT_EQ(world.actors().size(), 1u);
  const ActorView& car = world.actors().front();
  EXPECT_EQ(car.id, follower);
  EXPECT_TRUE(car.background);
  EXPECT_NEAR(car.pose.position.y, kSingleLane, 0.01);
  EXPECT_NEAR(car.pose.heading, 0.0, 1e-6);
  EXPECT_LT(Norm(car.velocity), 0.1);
  const double ego_rear = world.ego().pose.position.x - 0.5 * world.ego().length;
  const double car_front = car.pose.position.x + 0.5 * car.length;
  const double gap = ego_rear - car_front;
  EXPECT_GT(gap, 0.5);
  EXPECT_LT(gap, 5.0);  // SUMO's minGap is 2.5 m
  EXPECT_EQ(world.ego().pose.position.x, 300.0);
}

TEST(WorldTest, ScriptedOverlapIsOneContactUntilItEnds) {
  World world(StraightRoad(100.0));
  const ActorId prop = world.AddScriptedActor(
      ScriptedActorSpec{ActorKind::kPedestrian, Pose2{{130.0, kEastboundLane0}, 0.0}, 0.5, 0.5});
  world.Step(VehicleControl{.brake = 1.0});
  EXPECT_TRUE(world.new_contacts().empty());
  ASSERT_EQ(world.actors().size(), 1u);
  EXPECT_EQ(world.actors()[0].id, prop);
  EXPECT_FALSE(world.actors()[0].background);

  // Walk into the ego's front corner.
  world.SetActorPose(prop, Pose2{{102.3, kEastboundLane0 + 0.8}, 0.0}, {});
  world.Step(VehicleControl{.brake = 1.0});
  ASSERT_EQ(world.new_contacts().size(), 1u);
  const ContactEvent& event = world.new_contacts()[0];
  EXPECT_EQ(event.other, prop);
  EXPECT_EQ(event.other_kind, ActorKind::kPedestrian);
  EXPECT_EQ(event.tick, 2);
  EXPECT_EQ(event.position, world.ego().pose.position);
  for (int i = 0; i < 20; ++i) {
    world.Step(VehicleControl{.brake = 1.0});
    EXPECT_TRUE(world.new_contacts().empty());
  }
  world.SetActorPose(prop, Pose2{{110.0, kEastboundLane0}, 0.0}, {});
  world.Step(VehicleControl{.brake = 1.0});
  EXPECT_TRUE(world.new_contacts().empty());
  world.SetActorPose(prop, Pose2{{102.3, kEastboundLane0}, 0.0}, {});
  world.Step(VehicleControl{.brake = 1.0});
  ASSERT_EQ(world.new_contacts().size(), 1u);
  EXPECT_EQ(world.new_contacts()[0].tick, 24);

  world.RemoveActor(prop);
  world.Step(VehicleControl{.brake = 1.0});
  EXPECT_TRUE(world.actors().empty());
  EXPECT_TRUE(world.new_contacts().empty());
}

TEST(WorldTest, OnlyOneWorldAtATime) {
  World first(StraightRoad(100.0));
  EXPECT_THROW(World second(StraightRoad(100.0)), std::runtime_error);
  first.Step(VehicleControl{});
  EXPECT_EQ(first.tick(), 1);
}

TEST(WorldTest, BadNetThrows) {
  WorldParams params = StraightRoad(100.0);
  params.net_file = kNetDir + "/missing.net.xml";
  EXPECT_THROW(World world(params), std::runtime_error);
  // The failed start leaves the process free for the next World.
  World world(StraightRoad(100.0));
  world.Step(VehicleControl{});
}

TEST(WorldTest, SignalsFollowSumosProgram) {
  WorldParams params;
  params.net_file = kNetDir + "/tls.net.xml";
  params.ego_start = Pose2{{-100.0, -4.8}, 0.0};
  World world(params);
  world.Step(VehicleControl{});
  // Program starts "rrrGGGgrrrGGGg": north-south red, east-west green.
  EXPECT_EQ(world.Signal("centre", 0), SignalState::kRed);
  EXPECT_EQ(world.Signal("centre", 3), SignalState::kGreen);
  EXPECT_EQ(world.Signal("centre", 6), SignalState::kGreen);
  EXPECT_EQ(world.Signal("centre", 99), SignalState::kOff);
  EXPECT_EQ(world.Signal("nowhere", 0), SignalState::kOff);
  // After 42 s the east-west phase turns yellow.
  for (int i = 0; i < 43 * 20; ++i) world.Step(VehicleControl{});
  EXPECT_EQ(world.Signal("centre", 3), SignalState::kYellow);
}

TEST(WorldTest, BackgroundRadiusChoosesNearbyOrigins) {
  WorldParams params;
  params.net_file = kNetDir + "/junction.net.xml";
  params.ego_start = Pose2{{-150.0, -4.8}, 0.0};
  params.background_vehicles = 6;
  params.background_radius = 30.0;  // only the western arm's edges come that close
  World world(params);
  // Spots within 40 m of the ego are refused, so a few cars may appear a tick or two later.
  for (int tick = 0; tick < 10; ++tick) world.Step(VehicleControl{.brake = 1.0});
  ASSERT_EQ(world.actors().size(), 6u);
  for (const ActorView& actor : world.actors()) {
    EXPECT_LT(actor.pose.position.x, -5.0);
    EXPECT_LT(std::abs(actor.pose.position.y), 7.0);
  }
}

// A car inserted at speed just behind the ego would hit it before SUMO's car-following
// sees the ego as its leader.
TEST(WorldTest, BackgroundCarsNeverAppearNextToTheEgo) {
  WorldParams params;
  params.net_file = kNetDir + "/junction.net.xml";
  params.ego_start = Pose2{{-150.0, -4.8}, 0.0};
  params.background_vehicles = 20;
  params.background_radius = 60.0;  // every origin edge passes near the ego
  World world(params);
  std::set<std::uint64_t> seen;
  for (int tick = 0; tick < 400; ++tick) {
    world.Step(VehicleControl{.brake = 1.0});
    EXPECT_TRUE(world.new_contacts().empty()) << "contact at tick " << tick;
    for (const ActorView& actor : world.actors()) {
      if (!seen.insert(actor.id.value).second) continue;
      EXPECT_GE(Distance(actor.pose.position, world.ego().pose.position), 35.0)
          << "actor " << actor.id.value << " appeared at tick " << tick;
    }
  }
  EXPECT_GE(seen.size(), 20u);
}

// Runs the junction with background traffic; one hash per tick over ego and actors.
std::vector<std::uint64_t> RunJunction(std::uint64_t seed, int ticks, std::size_t* max_actors) {
  WorldParams params;
  params.net_file = kNetDir + "/junction.net.xml";
  params.seed = seed;
  params.ego_start = Pose2{{-150.0, -4.8}, 0.0};
  params.background_vehicles = 20;
  World world(params);
  std::vector<std::uint64_t> hashes;
  *max_actors = 0;
  for (int tick = 0; tick < ticks; ++tick) {
    const VehicleControl control{.steer = tick > 200 && tick < 260 ? 0.1 : 0.0,
                                 .throttle = tick < 150 ? 0.5 : 0.0,
                                 .brake = tick >= 150 ? 0.2 : 0.0};
    world.Step(control);
    Hasher hasher;
    hasher.Add(world.ego().pose);
    hasher.Add(world.ego().velocity.x);
    hasher.Add(world.ego().velocity.y);
    for (const ActorView& actor : world.actors()) {
      hasher.Add(actor.id.value);
      hasher.Add(actor.pose);
      hasher.Add(actor.velocity.x);
      hasher.Add(actor.velocity.y);
    }
    for (const ContactEvent& contact : world.new_contacts()) hasher.Add(contact.other.value);
    hashes.push_back(hasher.value());
    *max_actors = std::max(*max_actors, world.actors().size());
  }
  return hashes;
}

TEST(WorldTest, SameSeedIsBitIdenticalOtherSeedDiffers) {
  constexpr int kTicks = 600;
  std::size_t actors_a = 0;
  std::size_t actors_b = 0;
  std::size_t actors_c = 0;
  const std::vector<std::uint64_t> a = RunJunction(7, kTicks, &actors_a);
  const std::vector<std::uint64_t> b = RunJunction(7, kTicks, &actors_b);
  const std::vector<std::uint64_t> c = RunJunction(8, kTicks, &actors_c);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  EXPECT_EQ(actors_a, 20u);
  EXPECT_EQ(actors_c, 20u);
}

}  // namespace
}  // namespace loopbench::sim
