// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace loopbench::routes {

/// Names of the built-in towns (their nets are built by netconvert at build time).
std::vector<std::string> BuiltInTownNames();

/// The .net.xml of a built-in town, or the path itself when `name_or_path` names a file.
/// @throws InputError when it is neither.
std::filesystem::path ResolveTown(const std::string& name_or_path);

}  // namespace loopbench::routes
