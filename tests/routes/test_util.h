// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// Helpers shared by the routes tests.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

namespace loopbench::routes::testing {

/// The first built-in town, as the build wrote it.
inline std::filesystem::path Town01GridNet() {
  return std::filesystem::path(LOOPBENCH_BINARY_DIR) / "towns" / "town01_grid.net.xml";
}

inline std::filesystem::path SharedData(const std::string& relative) {
  return std::filesystem::path(LOOPBENCH_SHARED_DATA) / relative;
}

/// Writes `text` to a fresh file in the test temp folder and returns its path.
inline std::filesystem::path WriteTempFile(const std::string& name, const std::string& text) {
  const std::filesystem::path folder = std::filesystem::temp_directory_path() /
                                       ("loopbench_routes_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(folder);
  const std::filesystem::path file = folder / name;
  std::ofstream(file) << text;
  return file;
}

}  // namespace loopbench::routes::testing

/// Skips the test when a file of the shared data folder is absent.
#define LOOPBENCH_REQUIRE_DATA(path)                                                         \
  do {                                                                                       \
    if (!std::filesystem::exists(path)) {                                                    \
      GTEST_SKIP() << "shared data not found: " << (path).string()                           \
                   << " (set LOOPBENCH_SHARED_DATA to the folder of third-party test data)"; \
    }                                                                                        \
  } while (false)
