// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// Private: what the Bench2Drive and DOS importers share, and the suite YAML kind that names
// third-party route files (docs/real_data.md).
#pragma once

#include <filesystem>
#include <string>

#include <yaml-cpp/yaml.h>

#include "loopbench/common/vec2.h"
#include "loopbench/scenarios/scenario.h"
#include "loopbench/scenarios/suite.h"

namespace loopbench::scenarios::internal {

/// True when a suite YAML names third-party route files (`bench2drive_routes:` or
/// `dos_routes:`) instead of listing routes.
bool IsImportedRouteSuite(const YAML::Node& root);

/// Loads such a suite (keys: name, seed, background_vehicles, criteria, carla_towns,
/// carla_xodr, and one of bench2drive_routes / dos_routes). Paths are relative to `file`.
/// @throws InputError with file, line:column and the reason.
Suite LoadImportedRouteSuite(const std::filesystem::path& file, const YAML::Node& root);

/// A route file given as the suite itself (`--suite FILE.xml`): a Bench2Drive route file, or a
/// DOS route file with its event file next to it (same stem, .json). The towns come from the
/// environment: LOOPBENCH_CARLA_TOWNS (required) and LOOPBENCH_CARLA_XODR (optional), which
/// `loopbench run --carla-towns DIR --carla-xodr DIR` set.
/// @throws InputError when LOOPBENCH_CARLA_TOWNS is unset or a file is malformed.
Suite LoadRouteFileSuite(const std::filesystem::path& route_file);

/// A placement at a fixed net-frame position (the trigger point of a route file).
Placement AbsolutePlacement(Vec2 position, const SourceMark& mark);

}  // namespace loopbench::scenarios::internal
