// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// The subcommands of `loopbench`. Each lives in its own <name>_command.cc and registers itself,
// so adding a command touches no other file.
#pragma once

#include <string>
#include <vector>

namespace loopbench::apps {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitBadInput = 2;

/// Arguments after the command name.
using Arguments = std::vector<std::string>;

struct Command {
  const char* name;
  const char* usage;  ///< Shown by --help: the synopsis line, then indented option lines.
  int (*run)(const Arguments& arguments);
};

/// Every registered command, sorted by name.
const std::vector<Command>& Commands();

/// Adds a command at static-initialisation time (use LOOPBENCH_COMMAND).
bool RegisterCommand(const Command& command);

/// Reads the value of the flag at `*i` and advances past it.
/// @throws InputError when the value is missing.
std::string FlagValue(const Arguments& arguments, size_t* i);

}  // namespace loopbench::apps

#define LOOPBENCH_COMMAND(identifier, ...) \
  static const bool identifier##_registered = ::loopbench::apps::RegisterCommand({__VA_ARGS__})
