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

}  // namespace loopbench::routes
