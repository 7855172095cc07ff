// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <string>
#include <vector>

#include "loopbench/common/route.h"
#include "loopbench/routes/road_network.h"

namespace loopbench::routes {

/// Plans the shortest lane-graph path through `keypoints` (net frame) and densifies it to
/// `spacing` metres with CARLA's road options.
/// @throws InputError (file = `source`, place = "keypoint N") when a keypoint is farther than
/// `max_match_distance` from any driving lane or two keypoints are not connected.
DenseRoute PlanRoute(const RoadNetwork& network, const std::vector<Vec2>& keypoints,
                     const std::string& source, double spacing = 1.0,
                     double max_match_distance = 5.0);

/// The stop lines whose signal link the route takes: the line of every signalised connection
/// whose junction lane (or, without internal lanes, whose target lane start) the route passes
/// within 1 m. A lane with a straight and a left-turn link thus gives the route one stop line,
/// the one of the turn it makes, so a red arrow for a turn it does not make never counts.
std::vector<StopLine> StopLinesOnRoute(const RoadNetwork& network, const DenseRoute& route);

}  // namespace loopbench::routes
