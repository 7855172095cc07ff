// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// Shared by the route-import tests: the real route files of ../shared/data as suites on the
// CARLA towns imported once into the build folder (<build>/carla_towns, from ../shared/data/xodr
// on first use), and a 20-tick start of an episode with the expert. The shared-data path, the
// temporary files and the skip come from the routes tests' helpers.
#pragma once

#include <filesystem>
#include <map>
#include <string>

#include <gtest/gtest.h>

#include "loopbench/agents/planner.h"
#include "loopbench/common/error.h"
#include "loopbench/runner/closed_loop.h"
#include "loopbench/runner/episode.h"
#include "loopbench/scenarios/suite.h"

#include "../routes/test_util.h"

namespace loopbench::scenarios::testing {

using routes::testing::SharedData;

/// The imported towns, shared by every test of the build (imported on first use).
inline std::filesystem::path CarlaTownsDir() {
  return std::filesystem::path(LOOPBENCH_BINARY_DIR) / "carla_towns";
}

/// Writes a suite of route files (docs/real_data.md) and returns its path.
inline std::filesystem::path WriteRouteSuite(const std::string& name, const std::string& body) {
  return routes::testing::WriteTempFile(
      name + ".yaml", "name: " + name + "\nseed: 2026\nbackground_vehicles: 10\ncarla_towns: " +
                          CarlaTownsDir().string() +
                          "\ncarla_xodr: " + SharedData("xodr").string() + "\n" + body);
}

inline std::filesystem::path Bench2DriveSuite(const std::string& xml = "bench2drive220.xml") {
  return WriteRouteSuite("b2d_" + std::filesystem::path(xml).stem().string(),
                         "bench2drive_routes: " + SharedData("bench2drive/" + xml).string() + "\n");
}

inline std::filesystem::path DosSuite() {
  std::string body = "dos_routes:\n";
  for (int i = 1; i <= 4; ++i) {
    const std::string stem = SharedData("dos/DOS_0" + std::to_string(i) + "_town05").string();
    body += "  - {routes: " + stem + ".xml, events: " + stem + ".json}\n";
  }
  return WriteRouteSuite("dos_town05", body);
}

/// Runs `ticks` ticks of an episode with the expert. Returns why it did not start (the loop
/// could not be set up, a tick threw, or the route ended before `ticks` with a failure), empty
/// when it did.
inline std::string StartEpisode(const runner::PreparedEpisode& episode, int ticks = 20) {
  if (!episode.spec.refused.empty()) return "refused: " + episode.spec.refused;
  try {
    auto expert = agents::MakePlanner("expert");
    runner::ClosedLoop loop(episode, *expert, {});
    for (int i = 0; i < ticks; ++i) {
      const metrics::EndReason end = loop.Tick();
      if (end == metrics::EndReason::kCompleted) return "";
      if (end != metrics::EndReason::kNone) {
        return "ended at tick " + std::to_string(i + 1) + " (reason " +
               std::to_string(static_cast<int>(end)) + ")";
      }
    }
  } catch (const std::exception& error) {
    return error.what();
  }
  return "";
}

}  // namespace loopbench::scenarios::testing

/// Skips the test when a file of the shared data folder is absent (the routes tests' skip).
#define LOOPBENCH_REQUIRE_SHARED(path) LOOPBENCH_REQUIRE_DATA(path)
