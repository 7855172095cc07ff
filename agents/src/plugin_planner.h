// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <memory>
#include <string>

#include "loopbench/agents/planner.h"

namespace loopbench::agents {

/// Loads a shared-library plugin (loopbench/agents/plugin_abi.h) and makes one instance.
/// @throws InputError: missing file, not loadable, missing entry symbol, wrong ABI version,
/// too small a table, or create() failing.
std::unique_ptr<Planner> LoadPluginPlanner(const std::string& path, const std::string& config);

}  // namespace loopbench::agents
