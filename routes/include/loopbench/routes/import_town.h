// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <filesystem>
#include <string>

#include "loopbench/common/vec2.h"

namespace loopbench::routes {

/// What ImportOpenDrive wrote.
struct ImportedTown {
  std::string town;                      ///< The xodr file's stem, e.g. "Town01".
  std::filesystem::path net_file;        ///< <out>/<town>.net.xml
  std::filesystem::path transform_file;  ///< <out>/<town>.transform.json
  std::filesystem::path log_file;        ///< <out>/<town>.netconvert.log (netconvert's output)
  Vec2 net_offset;  ///< x_net = x_carla + offset.x, y_net = -y_carla + offset.y
};

/// Converts an OpenDRIVE file (a CARLA town) to a SUMO net with netconvert, with the options of
/// CARLA's netconvert_carla.py (all lanes kept with their types, 1 m curve resolution, original
/// OpenDRIVE ids kept) and loopbench's lane typemap, and writes the CARLA-to-net transform as
/// JSON next to it. SUMO_HOME comes from the environment, else the build's SUMO data folder.
/// The written net loads with RoadNetwork::Load; CARLA coordinates map with CarlaToNet.
/// @throws InputError naming the xodr file and netconvert's last error line when netconvert
/// fails, the file is missing, or `out_dir` cannot be created.
ImportedTown ImportOpenDrive(const std::filesystem::path& xodr_file,
                             const std::filesystem::path& out_dir);

}  // namespace loopbench::routes
