// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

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
