// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// `loopbench validate FILE...`: every problem of every scenario file, before anything runs.
#include <iostream>

#include "loopbench/common/error.h"
#include "loopbench/scenarios/scenario_file.h"

#include "command.h"

namespace loopbench::apps {
namespace {

int Validate(const Arguments& args) {
  if (args.empty()) throw InputError("command line", "validate", "name at least one scenario file");
  scenarios::ScenarioValidator validator;
  size_t problems = 0;
  size_t bad_files = 0;
  for (const std::string& file : args) {
    const auto diagnostics = validator.Validate(file);
    for (const auto& diagnostic : diagnostics) std::cerr << diagnostic.ToString() << "\n";
    problems += diagnostics.size();
    if (!diagnostics.empty()) ++bad_files;
  }
  if (problems > 0) {
    std::cerr << problems << " problem(s) in " << bad_files << " of " << args.size()
              << " file(s)\n";
    return kExitBadInput;
  }
  std::cout << args.size() << " scenario file(s) OK\n";
  return kExitOk;
}

}  // namespace

LOOPBENCH_COMMAND(validate, "validate",
                  "validate FILE...\n"
                  "    Checks scenario files (docs/scenario_language.md) against their towns and\n"
                  "    routes and prints every problem as file:line:column: reason.",
                  Validate);

}  // namespace loopbench::apps
