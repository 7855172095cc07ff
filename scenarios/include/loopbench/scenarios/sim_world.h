// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// The one adapter between the scenario engine and the simulation core.
#pragma once

#include <memory>

#include "loopbench/routes/road_network.h"
#include "loopbench/scenarios/scenario_episode.h"

namespace loopbench::sim {
class World;
}  // namespace loopbench::sim

namespace loopbench::scenarios {

/// A ScenarioWorld over sim::World: actors through AddActor (models to sim's subtypes), poses
/// through SetActorPose, lights through FreezeSignal, doors, and the BackgroundActivity hooks
/// sim has (set_max_speed, leave_space_in_front, stop/start front/back vehicles, remove/readd
/// road lane, handle_junction's clear_junction and stop_entries, switch_route_sources,
/// leave_crossing_space). Hooks sim has no equivalent for yet (change_road_behavior,
/// change_opposite_behavior, extend_road_exit) are no-ops. Both must outlive it.
std::unique_ptr<ScenarioWorld> MakeSimWorld(sim::World& world, const routes::RoadNetwork& network);

}  // namespace loopbench::scenarios
