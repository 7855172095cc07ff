// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// The `loopbench` command: dispatches to a subcommand and maps exceptions to exit codes.
#include <iostream>
#include <string>
#include <vector>

#include "loopbench/common/error.h"

#include "command.h"

namespace loopbench::apps {
namespace {

void PrintUsage() {
  std::cout << "loopbench: a headless closed-loop driving benchmark.\n\nUsage:\n";
  for (const Command& command : Commands()) std::cout << "  loopbench " << command.usage << "\n";
  std::cout << "  loopbench --help\n    Shows this help.\n\n"
               "Exit codes: 0 success, 1 internal error, 2 bad input (the message names the "
               "file and place).\n";
}

int Dispatch(const std::vector<std::string>& args) {
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    PrintUsage();
    return args.empty() ? kExitBadInput : kExitOk;
  }
  for (const Command& command : Commands()) {
    if (args[0] != command.name) continue;
    // `loopbench CMD --help` shows that command's usage, whatever else is on the line.
    for (size_t i = 1; i < args.size(); ++i) {
      if (args[i] == "--help" || args[i] == "-h") {
        std::cout << "Usage: loopbench " << command.usage << "\n";
        return kExitOk;
      }
    }
    return command.run(Arguments(args.begin() + 1, args.end()));
  }
  throw InputError("command line", args[0], "unknown command (see loopbench --help)");
}

}  // namespace
}  // namespace loopbench::apps

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  try {
    return loopbench::apps::Dispatch(args);
  } catch (const loopbench::InputError& error) {
    std::cerr << "loopbench: error: " << error.what() << "\n";
    return loopbench::apps::kExitBadInput;
  } catch (const std::exception& error) {
    std::cerr << "loopbench: internal error: " << error.what() << "\n";
    return loopbench::apps::kExitFailure;
  }
}
