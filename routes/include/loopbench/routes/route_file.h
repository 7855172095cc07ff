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
  std::string scenario_type;    ///< First <scenario type=...>, empty when none.
  std::vector<Vec2> keypoints;  ///< In the file's frame (CARLA's for Bench2Drive/DOS files).
  bool carla_frame{false};      ///< True when keypoints are CARLA coordinates (y flipped).
};

/// Reads a route file in any of three formats, told apart by their elements (never by line
/// layout):
/// - Bench2Drive / CARLA leaderboard 2.0: `<routes><route id town><waypoints><position x y z/>
///   ...</waypoints><scenarios><scenario name type>...` (CARLA frame).
/// - DOS / leaderboard 1.0: `<routes><route id town><waypoint x y z pitch roll yaw/>...`
///   (CARLA frame).
/// - loopbench's own: `<routes frame="net"><route id town><keypoint x y/>...</route></routes>`,
///   keypoints in the net frame (carla_frame = false). `frame="carla"` marks CARLA coordinates.
///   An optional `<scenario type>` child names the scenario.
/// Every route needs an id, a town and at least two keypoints.
/// @throws InputError with the file, the element (route id or index, keypoint index, line) and
/// the reason.
std::vector<RouteSpec> LoadRouteFile(const std::filesystem::path& route_file);

/// CARLA to net coordinates: x_net = x + offset.x, y_net = -y + offset.y.
Vec2 CarlaToNet(Vec2 carla, Vec2 net_offset);

}  // namespace loopbench::routes
