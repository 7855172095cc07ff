// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// The `loopbench` command: parses flags, calls the runner, maps exceptions to exit codes.
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "loopbench/agents/planner.h"
#include "loopbench/common/error.h"
#include "loopbench/routes/towns.h"
#include "loopbench/runner/suite_runner.h"
#include "loopbench/scenarios/suite.h"

namespace {

constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;
constexpr int kExitBadInput = 2;

constexpr const char* kUsage = R"(loopbench: a headless closed-loop driving benchmark.

Usage:
  loopbench run [--suite NAME|FILE] [--agent NAME] [--out DIR] [--overwrite] [--bev]
      Runs every route of a suite with one planner and prints the leaderboard table.
      --suite      built-in suite name or suite YAML file (default: town01_default)
      --agent      built-in planner (default: expert)
      --out        results folder (default: results/latest)
      --overwrite  replace a run already in --out
      --bev        also write a top-view picture of each route (routes/<id>_bev.png)
  loopbench towns      Lists the built-in towns.
  loopbench planners   Lists the built-in planners.
  loopbench --help     Shows this help.

Exit codes: 0 success, 1 internal error, 2 bad input (the message names the file and place).
)";

/// Reads `--flag VALUE`; throws when the value is missing.
std::string FlagValue(const std::vector<std::string>& args, size_t* i) {
  if (*i + 1 >= args.size()) {
    throw loopbench::InputError("command line", args[*i], "needs a value");
  }
  return args[++*i];
}

int Run(const std::vector<std::string>& args) {
  loopbench::runner::RunOptions options;
  options.suite = loopbench::scenarios::kDefaultSuite;
  for (size_t i = 1; i < args.size(); ++i) {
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
      throw loopbench::InputError("command line", arg,
                                  "unknown option of 'run' (see loopbench --help)");
    }
  }
  const auto summary = loopbench::runner::RunSuite(
      options, [](const std::string& line) { std::cout << line << std::endl; });
  std::cout << "\n" << summary.table_markdown << "\nResults: " << options.out_dir.string() << "\n";
  return kExitOk;
}

int Dispatch(const std::vector<std::string>& args) {
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    std::cout << kUsage;
    return args.empty() ? kExitBadInput : kExitOk;
  }
  if (args[0] == "run") return Run(args);
  if (args[0] == "towns") {
    for (const auto& name : loopbench::routes::BuiltInTownNames()) std::cout << name << "\n";
    return kExitOk;
  }
  if (args[0] == "planners") {
    for (const auto& name : loopbench::agents::BuiltInPlannerNames()) std::cout << name << "\n";
    return kExitOk;
  }
  throw loopbench::InputError("command line", args[0], "unknown command (see loopbench --help)");
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  try {
    return Dispatch(args);
  } catch (const loopbench::InputError& error) {
    std::cerr << "loopbench: error: " << error.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& error) {
    std::cerr << "loopbench: internal error: " << error.what() << "\n";
    return kExitFailure;
  }
}
