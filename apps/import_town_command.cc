// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// `loopbench import-town`: an OpenDRIVE map (a CARLA town) to a SUMO net loopbench can drive on.
#include <cstdio>
#include <iostream>

#include "loopbench/common/error.h"
#include "loopbench/routes/import_town.h"
#include "loopbench/routes/road_network.h"

#include "command.h"

namespace loopbench::apps {
namespace {

int ImportTown(const Arguments& args) {
  std::string xodr;
  std::string out_dir;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg == "--xodr") {
      xodr = FlagValue(args, &i);
    } else if (arg == "--out") {
      out_dir = FlagValue(args, &i);
    } else {
      throw InputError("command line", arg,
                       "unknown option of 'import-town' (see loopbench --help)");
    }
  }
  if (xodr.empty()) throw InputError("command line", "--xodr", "missing: the OpenDRIVE file");
  if (out_dir.empty()) throw InputError("command line", "--out", "missing: the output folder");
  const routes::ImportedTown town = routes::ImportOpenDrive(xodr, out_dir);
  const routes::RoadNetwork net = routes::RoadNetwork::Load(town.net_file);
  char offset[96];
  std::snprintf(offset, sizeof offset, "%.2f, %.2f", town.net_offset.x, town.net_offset.y);
  std::cout << town.net_file.string() << ": " << net.lanes().size() << " lanes, "
            << net.junctions().size() << " junctions, net offset (" << offset << ")\n"
            << town.transform_file.string() << ": x_net = x + " << town.net_offset.x
            << ", y_net = -y + " << town.net_offset.y << "\n";
  return kExitOk;
}

}  // namespace

LOOPBENCH_COMMAND(import_town, "import-town",
                  "import-town --xodr FILE --out DIR\n"
                  "    Converts an OpenDRIVE map (a CARLA town) to DIR/<town>.net.xml with\n"
                  "    netconvert and writes DIR/<town>.transform.json, the CARLA-to-net\n"
                  "    transform (x_net = x + offset.x, y_net = -y + offset.y).\n"
                  "    --xodr       the .xodr file\n"
                  "    --out        output folder (created when missing)",
                  ImportTown);

}  // namespace loopbench::apps
