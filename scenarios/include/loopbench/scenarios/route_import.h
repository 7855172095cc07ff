// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// Third-party route files as suites: Bench2Drive / leaderboard 2.0 route XML and DOS's
// leaderboard 1.0 route XML + event JSON, on CARLA towns imported with `loopbench import-town`
// (docs/real_data.md).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "loopbench/common/vec2.h"
#include "loopbench/scenarios/suite.h"

namespace loopbench::scenarios {

/// Where the CARLA towns of third-party route files are.
struct CarlaTowns {
  /// Folder of imported towns: <Town>.net.xml and <Town>.transform.json, as
  /// `loopbench import-town --out DIR` writes them.
  std::filesystem::path dir;
  /// Optional folder of CARLA OpenDRIVE maps (<Town>.xodr): a town missing from `dir` is
  /// imported from here into `dir` on first use. Empty: never import.
  std::filesystem::path xodr_dir;
};

/// A CARLA town looked up in CarlaTowns.
struct CarlaTown {
  std::filesystem::path net;  ///< The .net.xml; empty when the town is not available.
  Vec2 net_offset;            ///< CARLA to net: x + offset.x, -y + offset.y (transform.json).
  std::string missing;        ///< Why the town is not available, empty when it is.
};

/// Finds (or, with `xodr_dir`, imports) a town. Never throws for a town that is absent: the
/// reason is in `missing`. @throws InputError when an import fails or a transform is malformed.
CarlaTown FindCarlaTown(const CarlaTowns& towns, const std::string& town);

/// Suite-level settings of an imported route suite.
struct RouteImportOptions {
  std::string name;
  std::uint64_t seed{0};
  int background_vehicles{0};
  std::string criteria_profile{"bench2drive"};
  std::string background_mode{"random"};  ///< EpisodeSpec::background_mode.
  int background_pedestrians{0};          ///< EpisodeSpec::background_pedestrians.
  CarlaTowns towns;
};

/// One route of a Bench2Drive route file becomes one episode: route id = the XML id (records
/// are `RouteScenario_<id>_rep0`, as Bench2Drive's), keypoints = its waypoints in the net frame,
/// its `<scenario>` = the built-in type of that name with the children mapped onto the type's
/// parameters (MapBench2DriveParameters), the trigger point = T (projected onto the route),
/// the weather = the one of Bench2Drive's 23 that the route's first `<weather>` equals (or is
/// nearest to). Routes that cannot run (town not available, unknown type, several scenarios,
/// parameters the type does not take) carry the reason in `refused`, with an empty `town` when
/// the town is missing. @throws InputError when the file itself is malformed.
Suite LoadBench2DriveRoutes(const std::filesystem::path& route_file,
                            const RouteImportOptions& options);

/// A DOS route file and its event file (opendilab/DOS DOS_benchmark/DOS_0X_town05.xml/.json).
struct DosFiles {
  std::filesystem::path routes;
  std::filesystem::path events;
};

/// Every route of the DOS files becomes an episode of the JSON's type (DOS_01..DOS_04), route
/// id `<type>_<xml id>`. Each route is planned on its town; its event is the first of the JSON
/// whose trigger lies within 2 m and 10 degrees of the route (DOS's TRIGGER_THRESHOLD and
/// TRIGGER_ANGLE_THRESHOLD); the event's positions and the map give the type's parameters
/// (catalogue 3.3 to 3.6). Routes without a matching event, or whose town is missing, carry
/// the reason in `refused`. @throws InputError when a file is malformed.
Suite LoadDosRoutes(const std::vector<DosFiles>& files, const RouteImportOptions& options);

}  // namespace loopbench::scenarios
