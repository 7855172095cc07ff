// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "loopbench/common/vec2.h"

namespace loopbench::routes {

/// One route as a route file gives it: keypoints to plan through, in file coordinates.
struct RouteSpec {
  std::string id;
  std::string town;
  std::string scenario_type;        ///< First <scenario type=...>, empty when none.
  std::vector<Vec2> keypoints;      ///< In the file's frame (CARLA's for Bench2Drive/DOS files).
  bool carla_frame{false};          ///< True when keypoints are CARLA coordinates (y flipped).
};

/// Reads Bench2Drive's leaderboard-2.0 XML (<route><waypoints><position/>) or the
/// leaderboard-1.0 XML of DOS (<route><waypoint/>).
/// @throws InputError with the file, the element and the reason.
std::vector<RouteSpec> LoadRouteFile(const std::filesystem::path& route_file);

/// CARLA to net coordinates: x_net = x + offset.x, y_net = -y + offset.y.
Vec2 CarlaToNet(Vec2 carla, Vec2 net_offset);

}  // namespace loopbench::routes
