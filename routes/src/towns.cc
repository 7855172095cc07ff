// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include "loopbench/routes/towns.h"

#include <cstdlib>

#include "loopbench/common/error.h"

#ifndef LOOPBENCH_TOWNS_DIR
#error "LOOPBENCH_TOWNS_DIR must name the folder netconvert writes the built-in towns to"
#endif

namespace loopbench::routes {

std::vector<std::string> BuiltInTownNames() {
  return {"town01_grid",    "town02_stop_signs", "town03_one_way", "town04_arterial",
          "town05_parking", "town06_rural",      "town07_highway", "town08_dos_wide"};
}

std::filesystem::path ResolveTown(const std::string& name_or_path) {
  std::error_code error;
  if (std::filesystem::is_regular_file(name_or_path, error)) return name_or_path;

  std::string names;
  bool built_in = false;
  for (const std::string& name : BuiltInTownNames()) {
    names += (names.empty() ? "" : ", ") + name;
    built_in = built_in || name == name_or_path;
  }
  const std::string file_name = name_or_path + ".net.xml";
  // The environment overrides the build tree, so installed or relocated towns can be used.
  std::vector<std::filesystem::path> folders;
  if (const char* env = std::getenv("LOOPBENCH_TOWNS_DIR"); env != nullptr && *env != '\0') {
    folders.emplace_back(env);
  }
  folders.emplace_back(LOOPBENCH_TOWNS_DIR);
  for (const std::filesystem::path& folder : folders) {
    const std::filesystem::path candidate = folder / file_name;
    if (std::filesystem::is_regular_file(candidate, error)) return candidate;
  }
  if (built_in) {
    throw InputError(name_or_path, "",
                     "built-in town not found in " + folders.back().string() +
                         " (build the loopbench_towns target, or set LOOPBENCH_TOWNS_DIR)");
  }
  throw InputError(name_or_path, "",
                   "neither a file nor a built-in town (built-in towns: " + names + ")");
}

}  // namespace loopbench::routes
