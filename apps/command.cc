// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include "command.h"

#include <algorithm>
#include <cstring>

#include "loopbench/common/error.h"

namespace loopbench::apps {

namespace {
std::vector<Command>& Registry() {
  static std::vector<Command> commands;
  return commands;
}
}  // namespace

const std::vector<Command>& Commands() { return Registry(); }

bool RegisterCommand(const Command& command) {
  auto& commands = Registry();
  commands.push_back(command);
  std::sort(commands.begin(), commands.end(),
            [](const Command& a, const Command& b) { return std::strcmp(a.name, b.name) < 0; });
  return true;
}

std::string FlagValue(const Arguments& arguments, size_t* i) {
  if (*i + 1 >= arguments.size()) {
    throw InputError("command line", arguments[*i], "needs a value");
  }
  return arguments[++*i];
}

}  // namespace loopbench::apps
