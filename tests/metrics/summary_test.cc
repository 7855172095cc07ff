// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include <filesystem>
#include <vector>

#include <gtest/gtest.h>

#include "loopbench/metrics/results_io.h"
#include "loopbench/metrics/route_record.h"
#include "loopbench/metrics/tables.h"

namespace loopbench::metrics {
namespace {

RouteRecord Record(const std::string& id, const std::string& status, double route, double penalty) {
  RouteRecord record;
  record.route_id = id;
  record.status = status;
  record.score_route = route;
  record.score_penalty = penalty;
  record.score_composed = route * penalty;
  for (const char* key : kInfractionKeys) record.infractions[key];
  record.infractions["min_speed_infractions"] = {
      "Average speed is 100% of the surrounding traffic's one"};
  return record;
}

TEST(IsSuccess, CompletedWithOnlyMinSpeedEntries) {
  EXPECT_TRUE(IsSuccess(Record("a", "Completed", 100.0, 1.0)));
  EXPECT_TRUE(IsSuccess(Record("a", "Perfect", 100.0, 1.0)));
  EXPECT_FALSE(IsSuccess(Record("a", "Failed - TickRuntime", 50.0, 1.0)));
  RouteRecord hit = Record("a", "Completed", 100.0, 0.6);
  hit.infractions["collisions_vehicle"] = {"Agent collided ..."};
  EXPECT_FALSE(IsSuccess(hit));
  RouteRecord outside = Record("a", "Completed", 100.0, 1.0);
  outside.infractions["outside_route_lanes"] = {"Agent went outside ..."};
  EXPECT_FALSE(IsSuccess(outside));
}

TEST(Summarise, DividesByTheRouteCount) {
  const std::vector<RouteRecord> records = {Record("a", "Completed", 100.0, 1.0),
                                            Record("b", "Failed - Agent got blocked", 40.0, 0.5)};
  const SuiteSummary summary = Summarise(records, 4);
  EXPECT_DOUBLE_EQ(summary.driving_score, 30.0);  // (100 + 20) / 4
  EXPECT_DOUBLE_EQ(summary.success_rate, 0.25);
  EXPECT_DOUBLE_EQ(summary.mean_route_completion, 70.0);
  EXPECT_DOUBLE_EQ(summary.mean_infraction_score, 0.75);
  EXPECT_EQ(summary.route_count, 4);
  EXPECT_EQ(summary.evaluated, 2);
}

// merge_route_json.py adds in checkpoint order with plain float additions; 0.1 + 0.2 + 0.3
// differs from 0.3 + 0.2 + 0.1 in the last bit, so the order shows.
TEST(Summarise, AddsInCheckpointOrder) {
  std::vector<RouteRecord> records = {Record("RouteScenario_3_rep0", "Completed", 0.3, 1.0),
                                      Record("RouteScenario_2_rep0", "Completed", 0.2, 1.0),
                                      Record("RouteScenario_1_rep0", "Completed", 0.1, 1.0)};
  records[0].index = 2;
  records[1].index = 1;
  records[2].index = 0;
  ASSERT_NE((0.1 + 0.2) + 0.3, (0.3 + 0.2) + 0.1);
  EXPECT_EQ(Summarise(records, 3).driving_score, ((0.1 + 0.2) + 0.3) / 3);
}

// A merged file drops `index` and sorts by route_id descending as strings; reading it ranks the
// records by route number and repetition again, and its "driving score" is the checkpoint-order
// sum.
TEST(Summarise, MergedFileKeepsTheCheckpointSum) {
  std::vector<RouteRecord> records = {Record("RouteScenario_9_rep0", "Completed", 0.1, 1.0),
                                      Record("RouteScenario_10_rep0", "Completed", 0.2, 1.0),
                                      Record("RouteScenario_10_rep1", "Completed", 0.3, 1.0)};
  for (int i = 0; i < 3; ++i) records[static_cast<std::size_t>(i)].index = i;
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / "loopbench_summary_merged_test.json";
  WriteMerged(file, records, 3);
  const std::vector<RouteRecord> read = ReadRecords(file);
  std::filesystem::remove(file);
  ASSERT_EQ(read.size(), 3u);
  // The file holds them as strings sort descending: 9, 10_rep1, 10_rep0.
  EXPECT_EQ(read[0].route_id, "RouteScenario_9_rep0");
  EXPECT_EQ(read[0].index, 0);
  EXPECT_EQ(read[1].route_id, "RouteScenario_10_rep1");
  EXPECT_EQ(read[1].index, 2);
  EXPECT_EQ(read[2].route_id, "RouteScenario_10_rep0");
  EXPECT_EQ(read[2].index, 1);
  EXPECT_EQ(Summarise(read, 3).driving_score, ((0.1 + 0.2) + 0.3) / 3);
}

// Named routes (loopbench's "RouteScenario_Accident_1_rep0") have no route number: after the
// numbered ones, in file order.
TEST(Summarise, MergedFileNamedRoutesKeepFileOrder) {
  std::vector<RouteRecord> records = {Record("RouteScenario_Accident_1_rep0", "Completed", 1, 1),
                                      Record("RouteScenario_Accident_2_rep0", "Completed", 1, 1),
                                      Record("RouteScenario_5_rep0", "Completed", 1, 1)};
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / "loopbench_summary_named_test.json";
  WriteMerged(file, records, 3);
  const std::vector<RouteRecord> read = ReadRecords(file);
  std::filesystem::remove(file);
  ASSERT_EQ(read.size(), 3u);
  // File order (descending strings): Accident_2, Accident_1, 5.
  EXPECT_EQ(read[0].route_id, "RouteScenario_Accident_2_rep0");
  EXPECT_EQ(read[0].index, 1);
  EXPECT_EQ(read[1].index, 2);
  EXPECT_EQ(read[2].route_id, "RouteScenario_5_rep0");
  EXPECT_EQ(read[2].index, 0);
}

TEST(Summarise, NoRecords) {
  const SuiteSummary summary = Summarise({}, 220);
  EXPECT_DOUBLE_EQ(summary.driving_score, 0.0);
  EXPECT_DOUBLE_EQ(summary.success_rate, 0.0);
  EXPECT_EQ(summary.evaluated, 0);
}

TEST(Tables, LeaderboardMarkdown) {
  SuiteSummary summary;
  summary.driving_score = 45.813164;
  summary.success_rate = 0.1636363;
  summary.mean_route_completion = 77.5;
  summary.mean_infraction_score = 0.555;
  summary.route_count = 220;
  summary.evaluated = 218;
  const std::string table = FormatLeaderboardMarkdown({{"UniAD|Base", summary}});
  EXPECT_EQ(table,
            "| Run | Routes | RC | IS | DS | SR(%) |\n"
            "|---|---:|---:|---:|---:|---:|\n"
            "| UniAD\\|Base | 218/220 | 77.50 | 0.56 | 45.81 | 16.36 |\n");
}

}  // namespace
}  // namespace loopbench::metrics
