// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// The <scenario> and <weather> elements of Bench2Drive / CARLA leaderboard 2.0 route files.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "loopbench/common/vec2.h"

namespace loopbench::routes {

/// One child element of a route's `<scenario>` other than `trigger_point`, as written:
/// `<distance value="40"/>`, `<frequency from="32" to="184"/>`, `<start_actor_flow x y z/>`.
struct ScenarioParameterSpec {
  std::string tag;
  std::map<std::string, std::string> attributes;  ///< Every attribute, by name, as text.
  int line{0};                                    ///< 1-based line in the route file.
};

/// One `<scenario name type>` of a route.
struct RouteScenarioSpec {
  std::string name;  ///< e.g. "ParkingCutIn_1".
  std::string type;  ///< e.g. "ParkingCutIn".
  /// The `<trigger_point x y z yaw>` in the file's (CARLA) frame; nullopt when absent.
  std::optional<Vec2> trigger_point;
  double trigger_z{0.0};        ///< m.
  double trigger_yaw_deg{0.0};  ///< CARLA yaw, degrees clockwise from +x (left-handed frame).
  std::vector<ScenarioParameterSpec> parameters;  ///< In file order.
  int line{0};
};

/// A route's scenarios and its first `<weather>` (route_percentage 0), as the file gives them.
struct RouteScenarios {
  std::string route_id;
  std::string town;
  std::vector<RouteScenarioSpec> scenarios;
  /// The first `<weathers><weather>`'s numeric attributes (cloudiness, precipitation, ...,
  /// route_percentage); empty when the route has no `<weathers>`.
  std::map<std::string, double> weather;
  int line{0};
};

/// Reads the `<scenarios>` (and `<weathers>`) of every route of a Bench2Drive / leaderboard 2.0
/// route file, in file order; a route without `<scenarios>` gets an empty list. The keypoints
/// are LoadRouteFile's (route_file.h); the two agree on route ids and order.
/// @throws InputError with the file, the route and the line when a scenario has no type or a
/// trigger point's coordinate is not a number.
std::vector<RouteScenarios> LoadRouteScenarios(const std::filesystem::path& route_file);

}  // namespace loopbench::routes
