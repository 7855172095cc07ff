// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// Two dos100 cases where the expert waits half turned inside a junction (DOS_03: a left turn
// behind a truck) while background cars come up behind it on another of the junction's
// internal lanes. SUMO's car-following takes the ego as a leader only on its own lane; without
// sim's guard (SumoTraffic::KeepClearOfEgo) a background car ran into it in both.
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "loopbench/runner/suite_runner.h"

namespace loopbench::runner {
namespace {

TEST(DosRearEnd, BackgroundCarsStopShortOfAnEgoWaitingInsideTheJunction) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / "loopbench_dos_rear_end";
  std::filesystem::create_directories(dir);
  const std::filesystem::path cases =
      std::filesystem::path(LOOPBENCH_SOURCE_DIR) / "scenarios/suites/dos100";
  {
    // As dos100.yaml runs them: its seed, background and criteria.
    std::ofstream suite(dir / "suite.yaml");
    suite << "name: dos_rear_end\nseed: 2000\nbackground_vehicles: 20\ncriteria: dos\nroutes:\n"
          << "  - scenario: " << (cases / "DOS_03_1.yaml").string() << "\n"
          << "  - scenario: " << (cases / "DOS_03_25.yaml").string() << "\n";
  }
  RunOptions options;
  options.suite = dir / "suite.yaml";
  options.agent = "expert";
  options.workers = 2;
  options.overwrite = true;
  options.out_dir = dir / "run";
  const RunSummary run = RunSuite(options);
  std::filesystem::remove_all(dir);
  ASSERT_EQ(run.records.size(), 2u);
  for (const metrics::RouteRecord& record : run.records) {
    EXPECT_NEAR(record.score_route, 100.0, 1e-6) << record.route_id << ": " << record.status;
    for (const auto& [key, messages] : record.infractions) {
      if (key.rfind("collisions", 0) == 0) {
        EXPECT_TRUE(messages.empty()) << record.route_id << ": " << key << ": " << messages.front();
      }
    }
  }
}

}  // namespace
}  // namespace loopbench::runner
