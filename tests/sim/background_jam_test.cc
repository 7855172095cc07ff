// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
//
// BackgroundActivity traffic does not jam the ego's way (scenario-catalogue.md 1.4): cars ahead
// of the ego on a minor approach get through the junction-entry flows on the main road, and
// SUMO traffic is not held up by a scripted actor waiting beside the road.
#include <cmath>
#include <cstdint>
#include <map>
#include <numbers>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "loopbench/sim/world.h"

namespace loopbench::sim {
namespace {

const std::string kNetDir = SIM_TEST_NET_DIR;

// tests/sim/data/junction.*: a priority junction at the origin; the two-lane east-west road has
// priority, the one-lane north-south road yields (northbound at x = +1.6).
TEST(BackgroundJamTest, CarsAheadOnAMinorApproachGetThroughTheJunctionEntryFlows) {
  WorldParams params;
  params.net_file = kNetDir + "/junction.net.xml";
  params.seed = 5;
  params.ego_start = Pose2{{1.6, -35.0}, std::numbers::pi / 2.0};
  for (double y = -200.0; y <= 200.0; y += 5.0) params.ego_route.push_back({1.6, y});
  params.background_mode = BackgroundMode::kBench2Drive;
  World world(params);
  // The ego waits 35 m before the junction (within BackgroundActivity's junction detection
  // range, so the main road's entry sources run); the cars spawned ahead of it must cross.
  std::set<std::uint32_t> waiting;  // seen on the approach, between the ego and the junction
  bool crossed = false;
  for (int tick = 0; tick < 1200 && !crossed; ++tick) {  // 60 s
    world.Step(VehicleControl{.brake = 1.0});
    for (const ActorView& actor : world.actors()) {
      const Vec2 p = actor.pose.position;
      if (!actor.background || std::abs(p.x - 1.6) > 1.0) continue;
      if (p.y > -32.0 && p.y < -8.0) waiting.insert(actor.id.value);
      crossed = crossed || (p.y > 12.0 && waiting.count(actor.id.value) != 0);
    }
  }
  EXPECT_FALSE(waiting.empty());
  EXPECT_TRUE(crossed) << "no car ahead of the ego got across the main road in 60 s";
}

// tests/sim/data/single_lane.*: one 3.2 m lane each way, eastbound centred at y = -1.6.
TEST(BackgroundJamTest, TrafficPassesACyclistWaitingBesideTheRoad) {
  WorldParams params;
  params.net_file = kNetDir + "/single_lane.net.xml";
  params.seed = 3;
  params.ego_start = Pose2{{390.0, 1.6}, std::numbers::pi};  // out of the way, westbound
  params.background_vehicles = 8;
  World world(params);
  // Facing the road, its centre 1 m beyond the road's edge, as VehicleTurningRoute's cyclist before
  // it starts.
  world.AddActor(ActorSpec::Of(ActorSubtype::kBicycle, Pose2{{200.0, -4.2}, std::numbers::pi / 2.0},
                               "cyclist"));
  int passed = 0;
  std::map<std::uint32_t, double> last_x;
  for (int tick = 0; tick < 1200; ++tick) {  // 60 s
    world.Step(VehicleControl{.brake = 1.0});
    for (const ActorView& actor : world.actors()) {
      if (!actor.background || actor.pose.position.y > 0.0) continue;  // eastbound only
      const auto it = last_x.find(actor.id.value);
      if (it != last_x.end() && it->second <= 200.0 && actor.pose.position.x > 200.0) ++passed;
      last_x[actor.id.value] = actor.pose.position.x;
    }
  }
  EXPECT_GT(passed, 0) << "eastbound traffic queued behind the cyclist beside the road";
}

}  // namespace
}  // namespace loopbench::sim
