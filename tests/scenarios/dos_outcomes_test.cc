// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// Issue 9 item 6 (long: the whole dos100 suite twice): a planner blind to what it cannot see
// pays for it. The lane-follow baseline hits the hidden actor in most DOS_01, DOS_03 and DOS_04
// cases (the geometry and timing put it in a blind ego's path); the expert, which sees every
// actor, completes every route of every type without a collision of any kind.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "loopbench/runner/suite_runner.h"

namespace loopbench::runner {
namespace {

/// Per DOS type, the routes with a collision of `key` (collisions_pedestrian / _vehicle).
std::map<std::string, int> Collisions(const RunSummary& run, const std::string& key) {
  std::map<std::string, int> per_type;
  for (const metrics::RouteRecord& record : run.records) {
    const auto found = record.infractions.find(key);
    const std::string type = record.scenario_type.substr(0, 6);
    per_type[type] += found != record.infractions.end() && !found->second.empty() ? 1 : 0;
  }
  return per_type;
}

RunSummary RunDos100(const std::string& agent) {
  RunOptions options;
  options.suite = (std::filesystem::path(LOOPBENCH_SOURCE_DIR) / "scenarios/suites/dos100.yaml");
  options.agent = agent;
  options.workers = 2;
  options.overwrite = true;
  options.out_dir = std::filesystem::temp_directory_path() / ("loopbench_dos100_" + agent);
  RunSummary run = RunSuite(options);
  std::filesystem::remove_all(options.out_dir);
  return run;
}

/// Each route of the run that did not complete or had a collision, with what happened.
std::vector<std::string> FailedRoutes(const RunSummary& run) {
  std::vector<std::string> failed;
  for (const metrics::RouteRecord& record : run.records) {
    if (record.score_route < 100.0 - 1e-6) {
      failed.push_back(record.route_id + ": " + record.status + ", route completion " +
                       std::to_string(record.score_route));
    }
    for (const auto& [key, messages] : record.infractions) {
      if (key.rfind("collisions", 0) != 0) continue;
      for (const std::string& message : messages) {
        failed.push_back(record.route_id + ": " + key + ": " + message);
      }
    }
  }
  return failed;
}

TEST(Dos100Outcomes, LaneFollowHitsMostHiddenActorsTheExpertCompletesEveryRouteWithoutCollision) {
  const RunSummary blind = RunDos100("lane-follow");
  ASSERT_EQ(blind.records.size(), 100u);
  EXPECT_GT(Collisions(blind, "collisions_pedestrian")["DOS_01"], 12);  // of 25
  EXPECT_GT(Collisions(blind, "collisions_vehicle")["DOS_03"], 12);     // the hidden car
  EXPECT_GT(Collisions(blind, "collisions_vehicle")["DOS_04"], 12);     // the runner

  const RunSummary expert = RunDos100("expert");
  ASSERT_EQ(expert.records.size(), 100u);
  std::map<std::string, int> per_type;
  for (const metrics::RouteRecord& record : expert.records)
    ++per_type[record.scenario_type.substr(0, 6)];
  EXPECT_EQ(per_type, (std::map<std::string, int>{
                          {"DOS_01", 25}, {"DOS_02", 25}, {"DOS_03", 25}, {"DOS_04", 25}}));
  const std::vector<std::string> failed = FailedRoutes(expert);
  std::string text;
  for (const std::string& line : failed) text += "\n  " + line;
  EXPECT_TRUE(failed.empty()) << failed.size() << " expert failures:" << text;
}

}  // namespace
}  // namespace loopbench::runner
