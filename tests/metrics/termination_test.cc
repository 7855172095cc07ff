// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include "loopbench/metrics/criteria.h"

#include "trace_builders.h"

namespace loopbench::metrics {
namespace {

using testing::MakeTick;
using testing::StraightHeader;

/// Feeds `ticks` ticks of the ego standing at x = 10 with `speed`; returns the last reason.
EndReason StandStill(RouteEvaluator& evaluator, int ticks, double speed = 0.0) {
  EndReason reason = EndReason::kNone;
  for (int i = 1; i <= ticks; ++i) reason = evaluator.Update(MakeTick(i, 10.0, 0.0, speed));
  return reason;
}

TEST(Blocked, MoreThanSixtySecondsBelowMinSpeed) {
  RouteEvaluator not_yet(StraightHeader(100.0));
  EXPECT_EQ(StandStill(not_yet, 1199), EndReason::kNone);
  EXPECT_EQ(not_yet.Update(MakeTick(1200, 10.0, 0.0, 0.0)), EndReason::kNone);  // exactly 60 s

  RouteEvaluator blocked(StraightHeader(100.0));
  EXPECT_EQ(StandStill(blocked, 1201), EndReason::kBlocked);
  const RouteRecord record = blocked.Finish();
  EXPECT_EQ(record.status, "Failed - Agent got blocked");
  ASSERT_EQ(record.infractions.at("vehicle_blocked").size(), 1u);
  EXPECT_EQ(record.infractions.at("vehicle_blocked")[0],
            "Agent got blocked at (x=10.0, y=0.0, z=0.0)");
  EXPECT_DOUBLE_EQ(record.score_penalty, 1.0);
  EXPECT_DOUBLE_EQ(record.duration_game, 60.05);
}

TEST(Blocked, MovingResetsTheClock) {
  RouteEvaluator evaluator(StraightHeader(100.0));
  EXPECT_EQ(StandStill(evaluator, 1000), EndReason::kNone);
  EXPECT_EQ(evaluator.Update(MakeTick(1001, 10.0, 0.0, 0.1)), EndReason::kNone);  // 0.1 m/s moves
  for (int i = 1002; i <= 2201; ++i) {
    ASSERT_EQ(evaluator.Update(MakeTick(i, 10.0, 0.0, 0.0)), EndReason::kNone) << i;
  }
  EXPECT_EQ(evaluator.Update(MakeTick(2202, 10.0, 0.0, 0.0)), EndReason::kBlocked);
}

TEST(TickLimit, MoreThanFourThousandTicks) {
  RouteEvaluator evaluator(StraightHeader(100.0));
  EXPECT_EQ(StandStill(evaluator, 4000, 0.5), EndReason::kNone);
  EXPECT_EQ(evaluator.Update(MakeTick(4001, 10.0, 0.0, 0.5)), EndReason::kTickLimit);
  const RouteRecord record = evaluator.Finish();
  EXPECT_EQ(record.status, "Failed - TickRuntime");
  EXPECT_DOUBLE_EQ(record.duration_game, 200.05);
  EXPECT_DOUBLE_EQ(record.score_route, 9.0);  // at x = 10 the point at 10 m is not yet passed
  EXPECT_DOUBLE_EQ(record.score_composed, 9.0);
  // The route has ended: further ticks change nothing.
  EXPECT_EQ(evaluator.Update(MakeTick(4002, 50.0, 0.0, 0.5)), EndReason::kTickLimit);
  EXPECT_DOUBLE_EQ(evaluator.route_completion(), 9.0);
}

TEST(TickLimit, TheLimitIsAParameter) {
  CriteriaParams params;
  params.max_ticks = 10;
  RouteEvaluator evaluator(StraightHeader(100.0), params);
  EXPECT_EQ(StandStill(evaluator, 11, 0.5), EndReason::kTickLimit);
}

TEST(Deviation, ThirtyMetresFromTheRouteEndsIt) {
  RouteEvaluator close(StraightHeader(100.0));
  EXPECT_EQ(close.Update(MakeTick(1, 2.0, 29.9, 5.0)), EndReason::kNone);

  RouteEvaluator far(StraightHeader(100.0));
  EXPECT_EQ(far.Update(MakeTick(1, 2.0, 30.0, 5.0)), EndReason::kDeviated);
  const RouteRecord record = far.Finish();
  EXPECT_EQ(record.status, "Failed - Agent deviated from the route");
  ASSERT_EQ(record.infractions.at("route_dev").size(), 1u);
  EXPECT_EQ(record.infractions.at("route_dev")[0],
            "Agent deviated from the route at (x=2.0, y=30.0, z=0.0)");
}

TEST(Deviation, OnlyTheWindowAheadCounts) {
  // Jumping 40 m ahead along the route is 35 m from the closest point of [0, 5].
  RouteEvaluator evaluator(StraightHeader(100.0));
  EXPECT_EQ(evaluator.Update(MakeTick(1, 0.5, 0.0, 5.0)), EndReason::kNone);
  EXPECT_EQ(evaluator.Update(MakeTick(2, 40.5, 0.0, 5.0)), EndReason::kDeviated);
}

TEST(Deviation, TooMuchOfTheRouteDrivenFarAwayEndsIt) {
  // 20 m beside the route (>= 15 m, < 30 m) for more than 30 % of it.
  RouteEvaluator evaluator(StraightHeader(100.0));
  EndReason reason = EndReason::kNone;
  int tick = 0;
  while (reason == EndReason::kNone && tick < 1000) {
    ++tick;
    reason = evaluator.Update(MakeTick(tick, 0.25 * tick, 20.0, 5.0));
  }
  EXPECT_EQ(reason, EndReason::kDeviated);
  EXPECT_GT(0.25 * tick, 30.0);
  EXPECT_LT(0.25 * tick, 32.0);
}

TEST(Finish, StatusOverrideKeepsThePartialScore) {
  RouteEvaluator evaluator(StraightHeader(100.0));
  for (int i = 1; i <= 100; ++i) evaluator.Update(MakeTick(i, 0.25 * i, 0.0, 5.0));
  const RouteRecord record = evaluator.Finish("Failed - Agent crashed");
  EXPECT_EQ(record.status, "Failed - Agent crashed");
  EXPECT_DOUBLE_EQ(record.score_route, 24.0);
  EXPECT_DOUBLE_EQ(record.score_composed, 24.0);
  EXPECT_EQ(record.route_id, "RouteScenario_1_rep0");
  for (const char* key : kInfractionKeys) EXPECT_TRUE(record.infractions.contains(key)) << key;
}

}  // namespace
}  // namespace loopbench::metrics
