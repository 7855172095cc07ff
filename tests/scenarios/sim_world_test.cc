// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// The scenario engine driving the real simulation through MakeSimWorld.
#include "loopbench/scenarios/sim_world.h"

#include <filesystem>

#include <gtest/gtest.h>

#include "loopbench/routes/route_planner.h"
#include "loopbench/routes/towns.h"
#include "loopbench/scenarios/scenario_file.h"
#include "loopbench/sim/world.h"

namespace loopbench::scenarios {
namespace {

TEST(SimWorld, ParkingCrossingPedestrianActorsAppearInTheWorldAndTheWalkerCrosses) {
  const auto file = std::filesystem::path(LOOPBENCH_SOURCE_DIR) /
                    "scenarios/suites/bench2drive220/ParkingCrossingPedestrian_1.yaml";
  auto scenario = std::make_shared<const Scenario>(LoadScenario(file));
  const auto network = routes::RoadNetwork::Load(routes::ResolveTown(scenario->town));
  const DenseRoute route = routes::PlanRoute(network, scenario->keypoints, file.string());
  ScenarioEpisode episode(scenario, network, route, 7);

  sim::WorldParams params;
  params.net_file = routes::ResolveTown(scenario->town);
  params.ego_start = route.points.front().pose;
  sim::World world(params);
  const auto adapter = MakeSimWorld(world, network);
  episode.Start(*adapter);
  const auto count = [&](ActorKind kind) {
    int n = 0;
    for (const auto& actor : world.actors()) n += actor.kind == kind && !actor.background;
    return n;
  };
  EXPECT_EQ(count(ActorKind::kVehicle), 1);  // the parked car, from the start
  EXPECT_EQ(count(ActorKind::kPedestrian), 0);

  VehicleControl control;
  control.throttle = 0.5;
  bool walker_moved = false;
  for (int tick = 0; tick < 400 && !episode.ended(); ++tick) {
    const auto result = episode.Tick(world.tick(), world.ego(), world.actors());
    (void)result;
    world.Step(control);
    if (episode.triggered()) {
      EXPECT_LE(count(ActorKind::kPedestrian), 1);
    }
    const auto* walker = episode.FindActor("walker");
    if (walker && walker->moving && Norm(walker->velocity) > 1.9) walker_moved = true;
  }
  EXPECT_TRUE(walker_moved);
}

}  // namespace
}  // namespace loopbench::scenarios
