// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// `loopbench run --visibility` end to end: a DOS_04 case run with lane-follow writes
// routes/<id>.visibility.csv, whose rows show the runner inside the cameras' view yet hidden
// behind the trucks, then seen; the scores are those of the run without it.
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "loopbench/runner/suite_runner.h"

namespace loopbench::runner {
namespace {

std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream in(line);
  std::string field;
  while (std::getline(in, field, ',')) fields.push_back(field);
  return fields;
}

TEST(VisibilityRun, WritesPerTickCameraVisibilityOfTheScenarioActors) {
  const auto dir = std::filesystem::temp_directory_path() / "loopbench_visibility_run";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::filesystem::path source(LOOPBENCH_SOURCE_DIR);
  std::ofstream(dir / "suite.yaml")
      << "name: one_dos\nseed: 2000\nbackground_vehicles: 0\n"
         "criteria: dos\nroutes:\n  - scenario: "
      << (source / "scenarios/suites/dos100/DOS_04_1.yaml").string() << "\n";
  RunOptions options;
  options.suite = (dir / "suite.yaml").string();
  options.agent = "lane-follow";
  options.workers = 1;
  options.out_dir = dir / "plain";
  const RunSummary plain = RunSuite(options);
  options.out_dir = dir / "visibility";
  options.visibility = true;
  const RunSummary with = RunSuite(options);
  ASSERT_EQ(plain.records.size(), 1u);
  ASSERT_EQ(with.records.size(), 1u);
  EXPECT_EQ(with.records[0].score_composed, plain.records[0].score_composed);
  EXPECT_FALSE(std::filesystem::exists(dir / "plain/routes/DOS_04_1.visibility.csv"));

  std::ifstream csv(dir / "visibility/routes/DOS_04_1.visibility.csv");
  ASSERT_TRUE(csv.good());
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line,
            "tick,time_s,camera,actor_id,actor_name,kind,visible_pixels,total_pixels,"
            "pixel_fraction,los_fraction");
  // Per tick, the runner's pixels over the six cameras: {visible, total}.
  std::map<long, std::pair<long, long>> runner;
  std::map<std::string, int> names;
  while (std::getline(csv, line)) {
    const auto f = Split(line);
    ASSERT_EQ(f.size(), 10u) << line;
    ++names[f[4]];
    if (f[4] != "runner") continue;
    EXPECT_EQ(f[5], "vehicle");
    auto& [visible, total] = runner[std::stol(f[0])];
    visible += std::stol(f[6]);
    total += std::stol(f[7]);
    EXPECT_LE(std::stol(f[6]), std::stol(f[7])) << line;
  }
  for (const char* name : {"runner", "truck1", "truck2", "truck3", "truck4"}) {
    EXPECT_GT(names[name], 0) << name;
  }
  // Hidden in view on many ticks first, then seen.
  int hidden_in_view = 0;
  long first_seen = -1;
  for (const auto& [tick, pixels] : runner) {
    if (pixels.second > 0 && pixels.first == 0 && first_seen < 0) ++hidden_in_view;
    if (pixels.first > 0 && first_seen < 0) first_seen = tick;
  }
  EXPECT_GT(hidden_in_view, 20);
  EXPECT_GT(first_seen, runner.begin()->first);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace loopbench::runner
