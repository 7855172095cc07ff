// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// `loopbench towns` and `loopbench planners`: what is built in.
#include <iostream>

#include "loopbench/agents/planner.h"
#include "loopbench/common/error.h"
#include "loopbench/routes/towns.h"

#include "command.h"

namespace loopbench::apps {
namespace {

int PrintLines(const Arguments& args, const std::vector<std::string>& lines) {
  if (!args.empty()) throw InputError("command line", args[0], "this command takes no options");
  for (const auto& line : lines) std::cout << line << "\n";
  return kExitOk;
}

int Towns(const Arguments& args) { return PrintLines(args, routes::BuiltInTownNames()); }
int Planners(const Arguments& args) { return PrintLines(args, agents::BuiltInPlannerNames()); }

}  // namespace

LOOPBENCH_COMMAND(towns, "towns", "towns\n    Lists the built-in towns.", Towns);
LOOPBENCH_COMMAND(planners, "planners", "planners\n    Lists the built-in planners.", Planners);

}  // namespace loopbench::apps
