// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// `loopbench run`: a suite with one planner, then the leaderboard table.
#include <iostream>

#include "loopbench/common/error.h"
#include "loopbench/runner/suite_runner.h"
#include "loopbench/scenarios/suite.h"

#include "command.h"

namespace loopbench::apps {
namespace {

int Run(const Arguments& args) {
  runner::RunOptions options;
  options.suite = scenarios::kDefaultSuite;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg == "--suite") {
      options.suite = FlagValue(args, &i);
    } else if (arg == "--agent") {
      options.agent = FlagValue(args, &i);
    } else if (arg == "--out") {
      options.out_dir = FlagValue(args, &i);
    } else if (arg == "--overwrite") {
      options.overwrite = true;
    } else if (arg == "--bev") {
      options.bev = true;
    } else {
      throw InputError("command line", arg, "unknown option of 'run' (see loopbench --help)");
    }
  }
  const auto summary =
      runner::RunSuite(options, [](const std::string& line) { std::cout << line << std::endl; });
  std::cout << "\n" << summary.table_markdown << "\nResults: " << options.out_dir.string() << "\n";
  return kExitOk;
}

}  // namespace

LOOPBENCH_COMMAND(run, "run",
                  "run [--suite NAME|FILE] [--agent NAME] [--out DIR] [--overwrite] [--bev]\n"
                  "    Runs every route of a suite with one planner and prints the leaderboard.\n"
                  "    --suite      built-in suite name or suite YAML file (default: "
                  "town01_default)\n"
                  "    --agent      built-in planner (default: expert)\n"
                  "    --out        results folder (default: results/latest)\n"
                  "    --overwrite  replace a run already in --out\n"
                  "    --bev        also write a top-view picture of each route "
                  "(routes/<id>_bev.png)",
                  Run);

}  // namespace loopbench::apps
