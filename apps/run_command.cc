// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// `loopbench run`: a suite with one planner in worker processes, then the leaderboard table.
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <string>

#include "loopbench/common/error.h"
#include "loopbench/runner/suite_runner.h"
#include "loopbench/scenarios/suite.h"

#include "command.h"

namespace loopbench::apps {
namespace {

int IntValue(const Arguments& args, size_t* i) {
  const std::string flag = args[*i];
  const std::string text = FlagValue(args, i);
  try {
    size_t used = 0;
    const int value = std::stoi(text, &used);
    if (used == text.size()) return value;
  } catch (const std::exception&) {
  }
  throw InputError("command line", flag, "needs a whole number, not '" + text + "'");
}

std::string Clock(double seconds) {
  const long total = static_cast<long>(seconds + 0.5);
  char text[32];
  std::snprintf(text, sizeof text, "%ld:%02ld:%02ld", total / 3600, total / 60 % 60, total % 60);
  return text;
}

/// One line redrawn in place: routes done, failures, DS so far and the time left.
void DrawBar(const runner::RunProgress& state) {
  constexpr int kWidth = 30;
  const int filled = state.total > 0 ? kWidth * state.done / state.total : kWidth;
  std::string bar(static_cast<size_t>(filled), '#');
  bar.resize(kWidth, '.');
  if (!state.reason.empty()) {
    std::cout << "\r\033[K" << state.line << "\n  " << state.reason << "\n";
  }
  std::cout << "\r\033[K[" << bar << "] " << state.done << "/" << state.total << " routes  "
            << state.failed << " failed  DS " << std::fixed;
  std::cout.precision(2);
  std::cout << state.driving_score << "  elapsed " << Clock(state.elapsed_s) << "  ETA "
            << (state.eta_s >= 0 ? Clock(state.eta_s) : "?") << std::flush;
  std::cout.unsetf(std::ios::fixed);
  if (state.done == state.total) std::cout << "\n";
}

int Run(const Arguments& args) {
  runner::RunOptions options;
  options.suite = scenarios::kDefaultSuite;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg == "--suite" || arg == "--routes") {
      // --routes: Bench2Drive's name for a route file (docs/real_data.md).
      options.suite = FlagValue(args, &i);
    } else if (arg == "--carla-towns" || arg == "--carla-xodr") {
      // Where a route file's CARLA towns are; the suite loader reads them from the environment.
      const std::string dir = FlagValue(args, &i);
      setenv(arg == "--carla-towns" ? "LOOPBENCH_CARLA_TOWNS" : "LOOPBENCH_CARLA_XODR", dir.c_str(),
             1);
    } else if (arg == "--agent") {
      options.agent = FlagValue(args, &i);
    } else if (arg == "--out") {
      options.out_dir = FlagValue(args, &i);
    } else if (arg == "--overwrite") {
      options.overwrite = true;
    } else if (arg == "--bev") {
      options.bev = true;
    } else if (arg == "--video") {
      options.video = true;
    } else if (arg == "--visibility") {
      options.visibility = true;
    } else if (arg == "--workers") {
      options.workers = IntValue(args, &i);
    } else if (arg == "--resume") {
      options.resume = true;
    } else if (arg == "--force") {
      options.force = true;
    } else if (arg == "--repetitions") {
      options.repetitions = IntValue(args, &i);
    } else if (arg == "--route-timeout") {
      options.route_timeout_s = IntValue(args, &i);
    } else if (arg == "--shard") {
      const std::string text = FlagValue(args, &i);
      char rest = 0;
      if (std::sscanf(text.c_str(), "%d/%d%c", &options.shard_index, &options.shard_count, &rest) !=
          2) {
        throw InputError("command line", "--shard", "needs k/N (e.g. 2/8), not '" + text + "'");
      }
    } else {
      throw InputError("command line", arg, "unknown option of 'run' (see loopbench --help)");
    }
  }
  // A bar redrawn in place on a terminal; one plain line per route in a log.
  const bool terminal = isatty(STDOUT_FILENO) == 1;
  std::function<void(const std::string&)> lines;
  if (terminal) {
    options.on_progress = DrawBar;
  } else {
    lines = [](const std::string& line) { std::cout << line << std::endl; };
  }
  const auto summary = runner::RunSuite(options, lines);
  std::cout << "\n" << summary.table_markdown << "\nResults: " << options.out_dir.string() << "\n";
  return kExitOk;
}

}  // namespace

LOOPBENCH_COMMAND(
    run, "run",
    "run [--suite NAME|FILE] [--agent SPEC] [--out DIR] [--overwrite] [--bev] [--video]\n"
    "    [--visibility] [--workers N] [--resume [--force]] [--repetitions K] [--shard k/N]\n"
    "    [--route-timeout S] [--routes FILE.xml --carla-towns DIR [--carla-xodr DIR]]\n"
    "    Runs every route of a suite with one planner and prints the leaderboard.\n"
    "    --suite          built-in suite name or suite YAML file (default: town01_default)\n"
    "    --routes         a Bench2Drive or DOS route file (.xml; DOS: its .json beside it)\n"
    "    --carla-towns    folder of imported CARLA towns for --routes (import-town)\n"
    "    --carla-xodr     folder of CARLA .xodr maps: missing towns are imported\n"
    "    --agent          built-in planner, path/to/plugin.so[:CONFIG] or \"cmd:COMMAND\"\n"
    "                     (default: expert)\n"
    "    --out            results folder (default: results/latest)\n"
    "    --overwrite      replace a run already in --out\n"
    "    --bev            also write a top-view picture of each route (routes/<id>_bev.png)\n"
    "    --video          also write a video of each route (routes/<id>.avi: six cameras,\n"
    "                     BEV, speed, command, infractions) and a still at each infraction\n"
    "    --visibility     also write routes/<id>.visibility.csv: per tick, camera and\n"
    "                     scenario actor, visible / total instance pixels and 2D line of\n"
    "                     sight (docs/dos.md)\n"
    "    --workers        worker processes, one route each at a time (default: one per core)\n"
    "    --resume         finish the run in --out (after a kill or a crash)\n"
    "    --force          resume even if --out holds another suite's or agent's run\n"
    "    --repetitions    run each route K times with different seeds (default: 1)\n"
    "    --shard          run only slice k of N (1-based); join with 'merge'\n"
    "    --route-timeout  wall-clock seconds per route before it is ended as\n"
    "                     Failed - TickRuntime (default: 1800)",
    Run);

}  // namespace loopbench::apps
