// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "loopbench/common/pose2.h"
#include "loopbench/common/world_view.h"
#include "loopbench/scenarios/scenario.h"

namespace loopbench::scenarios {

/// A scripted actor that waits at its spawn pose and, once the ego comes within
/// `trigger_distance` of that pose, drives straight along its heading at constant `speed`.
struct ScriptedActorSpec {
  ActorKind kind{ActorKind::kVehicle};
  Pose2 pose;                    ///< Spawn pose, net frame; heading in radians.
  double length{4.5};            ///< m.
  double width{1.9};             ///< m.
  double speed{0.0};             ///< m/s once triggered.
  double trigger_distance{0.0};  ///< m; 0 starts at tick 0.
};

/// One episode of a suite: a route on a town, its actors and seeds. Immutable.
struct EpisodeSpec {
  std::string route_id;
  /// The criteria profile the route is scored with: "bench2drive" or "dos" (the suite's
  /// `criteria:` key; metrics::ProfileByName reads it).
  std::string criteria_profile{"bench2drive"};
  int index{0};                ///< Position in the suite, from 0.
  std::filesystem::path town;  ///< The .net.xml.
  std::string town_name;
  std::vector<Vec2> keypoints;  ///< Net frame.
  std::vector<ScriptedActorSpec> actors;
  int background_vehicles{0};
  /// The suite's `background:` key: "random" (background_vehicles on random routes, the
  /// default) or "bench2drive" (BackgroundActivity's density near the ego and parked cars in
  /// the town's parking slots; sim::BackgroundMode).
  std::string background_mode{"random"};
  /// The suite's `background_pedestrians:` SUMO persons near the ego.
  int background_pedestrians{0};
  std::uint64_t seed{0};  ///< Derived from the suite seed and the route id.
  std::string source;     ///< "file:line" of the route, for messages.
  /// The route's scenario (a `scenario:` file), null for a plain route. Run it with
  /// ScenarioEpisode (scenario_episode.h).
  std::shared_ptr<const Scenario> scenario;
  int weather{-1};  ///< Bench2Drive weather id, -1 when the route names none.
  /// Why the route cannot run (its scenario file has problems), empty when it can. The run
  /// records such a route as not run with this reason and goes on with the others.
  std::string refused;
};

/// A suite: the list of episodes a run evaluates. Immutable after loading.
struct Suite {
  std::string name;
  std::filesystem::path file;
  std::uint64_t seed{0};
  std::vector<EpisodeSpec> episodes;
};

/// Reads a suite YAML file (format: scenarios/suites/README.md). Strict: unknown keys, wrong
/// types and missing fields are errors.
/// @throws InputError with file, line:column and the reason.
Suite LoadSuite(const std::filesystem::path& file);

/// A built-in suite by name (scenarios/suites/<name>.yaml) or a suite file path.
/// @throws InputError listing the built-in suites when it is neither.
std::filesystem::path ResolveSuite(const std::string& name_or_path);

/// The suite `loopbench run` uses when --suite is omitted.
inline constexpr const char* kDefaultSuite = "town01_default";

}  // namespace loopbench::scenarios
