// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include "loopbench/common/error.h"
#include "loopbench/metrics/criteria.h"

#include "trace_builders.h"

namespace loopbench::metrics {
namespace {

using testing::DriveStraight;
using testing::MakeTick;
using testing::StraightHeader;

TEST(RouteCompletion, HalfWayOnAStraightRouteIsFiftyPercent) {
  Trace trace{StraightHeader(100.0), DriveStraight(0.0, 5.0, 203)};  // last x = 50.5
  RouteEvaluator evaluator(trace.header);
  for (const TickRecord& tick : trace.ticks) ASSERT_EQ(evaluator.Update(tick), EndReason::kNone);
  EXPECT_DOUBLE_EQ(evaluator.route_completion(), 50.0);
  const RouteRecord record = evaluator.Finish();
  EXPECT_DOUBLE_EQ(record.score_route, 50.0);
  EXPECT_DOUBLE_EQ(record.score_penalty, 1.0);
  EXPECT_DOUBLE_EQ(record.score_composed, 50.0);
  EXPECT_EQ(record.status, "Failed");
  EXPECT_DOUBLE_EQ(record.route_length, 100.0);
  EXPECT_DOUBLE_EQ(record.duration_game, 10.15);
}

TEST(RouteCompletion, IsRoundedToTwoDecimals) {
  // 3 m of a 7 m route: 42.857142...% -> 42.86.
  RouteEvaluator evaluator(StraightHeader(7.0));
  for (int i = 1; i <= 3; ++i) evaluator.Update(MakeTick(i, 3.5, 0.0, 5.0));
  EXPECT_DOUBLE_EQ(evaluator.route_completion(), 42.86);
}

TEST(RouteCompletion, WindowStopsAJumpFromSkippingWaypoints) {
  RouteEvaluator evaluator(StraightHeader(100.0));
  EXPECT_EQ(evaluator.Update(MakeTick(1, 0.5, 0.0, 5.0)), EndReason::kNone);
  EXPECT_DOUBLE_EQ(evaluator.route_completion(), 0.0);
  // 20 m ahead in one tick: only waypoints idx..idx+2 are examined.
  EXPECT_EQ(evaluator.Update(MakeTick(2, 20.5, 0.0, 5.0)), EndReason::kNone);
  EXPECT_DOUBLE_EQ(evaluator.route_completion(), 2.0);
  EXPECT_EQ(evaluator.Update(MakeTick(3, 20.5, 0.0, 5.0)), EndReason::kNone);
  EXPECT_DOUBLE_EQ(evaluator.route_completion(), 4.0);
}

TEST(RouteCompletion, ReachingTheEndCompletesAtOneHundred) {
  RouteEvaluator evaluator(StraightHeader(100.0));
  EndReason reason = EndReason::kNone;
  int used = 0;
  for (const TickRecord& tick : DriveStraight(0.0, 5.0, 500)) {
    ++used;
    reason = evaluator.Update(tick);
    if (reason != EndReason::kNone) break;
  }
  EXPECT_EQ(reason, EndReason::kCompleted);
  EXPECT_EQ(used, 402);  // x = 100.25 is the first position past the last point.
  const RouteRecord record = evaluator.Finish();
  EXPECT_DOUBLE_EQ(record.score_route, 100.0);
  EXPECT_DOUBLE_EQ(record.score_composed, 100.0);
  // Min-speed checkpoints are always logged, so Bench2Drive's "Perfect" does not happen.
  EXPECT_EQ(record.status, "Completed");
  EXPECT_TRUE(IsSuccess(record));
  // Checkpoints every 5 m (fired at 6, 12, ..., 96 m) and one at termination.
  const auto& checkpoints = record.infractions.at("min_speed_infractions");
  ASSERT_EQ(checkpoints.size(), 17u);
  EXPECT_EQ(checkpoints.front(), "Average speed is 100% of the surrounding traffic's one");
}

TEST(RouteCompletion, NearTheEndButNotPastItDoesNotComplete) {
  RouteEvaluator evaluator(StraightHeader(100.0));
  for (const TickRecord& tick : DriveStraight(0.0, 5.0, 401)) {  // last x = 100.0
    ASSERT_EQ(evaluator.Update(tick), EndReason::kNone);
  }
  EXPECT_DOUBLE_EQ(evaluator.route_completion(), 99.0);
}

TEST(MinSpeed, ReportsTheRatioOfMeanSpeeds) {
  RouteEvaluator evaluator(StraightHeader(100.0));
  for (TickRecord tick : DriveStraight(0.0, 5.0, 130)) {  // up to x = 32.25
    tick.background_vehicle_count = 3;
    tick.background_mean_speed = 4.0;
    evaluator.Update(tick);
  }
  const RouteRecord record = evaluator.Finish();
  const auto& checkpoints = record.infractions.at("min_speed_infractions");
  ASSERT_EQ(checkpoints.size(), 5u);  // at 6, 12, 18, 24, 30 m; none at termination (< 95 %).
  EXPECT_EQ(checkpoints[0], "Average speed is 125.0% of the surrounding traffic's one");
  EXPECT_DOUBLE_EQ(record.score_penalty, 1.0);
}

TEST(RouteEvaluator, RejectsARouteWithoutLength) {
  TraceHeader header;
  header.route_id = "r";
  header.route.points.resize(1);
  EXPECT_THROW(RouteEvaluator{header}, InputError);
}

TEST(RouteEvaluator, RejectsSignalsThatDoNotMatchTheStopLines) {
  StopLine line;
  RouteEvaluator evaluator(StraightHeader(100.0, {line}));
  EXPECT_THROW(evaluator.Update(MakeTick(1, 0.0, 0.0, 1.0)), InputError);
}

}  // namespace
}  // namespace loopbench::metrics
