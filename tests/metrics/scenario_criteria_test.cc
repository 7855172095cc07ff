// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// The criteria fed by the scenario engine's flags, the blocked suspension, the route timeouts and
// the DOS profile.
#include <gtest/gtest.h>

#include "loopbench/common/error.h"
#include "loopbench/metrics/criteria.h"

#include "trace_builders.h"

namespace loopbench::metrics {
namespace {

using testing::MakeTick;
using testing::StraightHeader;

RouteRecord YieldCheck(double emergency_x) {
  RouteEvaluator evaluator(StraightHeader(100.0));
  evaluator.Update(MakeTick(1, 10.0, 0.0, 5.0));
  TickRecord tick = MakeTick(2, 10.25, 0.0, 5.0);
  tick.emergency_vehicle_checks.push_back({ActorId{9}, Pose2{{emergency_x, 0.0}, 0.0}});
  evaluator.Update(tick);
  return evaluator.Finish();
}

TEST(YieldToEmergencyVehicle, EgoStillAheadWhenTheTestEndsFails) {
  const RouteRecord behind = YieldCheck(0.0);  // the emergency vehicle is 10 m behind
  ASSERT_EQ(behind.infractions.at("yield_emergency_vehicle_infractions").size(), 1u);
  EXPECT_EQ(behind.infractions.at("yield_emergency_vehicle_infractions")[0],
            "Agent failed to yield to an emergency vehicle");
  EXPECT_DOUBLE_EQ(behind.score_penalty, 0.7);

  const RouteRecord passed = YieldCheck(20.0);  // it got past the ego
  EXPECT_TRUE(passed.infractions.at("yield_emergency_vehicle_infractions").empty());
  EXPECT_DOUBLE_EQ(passed.score_penalty, 1.0);
}

/// Ticks 1..`ticks` of an ego at 5 m/s from x = 10, with a running yield test whose emergency
/// vehicle is `gap(k)` metres behind the ego on tick k (negative: ahead). The tick limit is
/// `max_ticks`.
RouteRecord RunningYieldTest(int ticks, Tick max_ticks, double (*gap)(int)) {
  CriteriaParams params;
  params.max_ticks = max_ticks;
  RouteEvaluator evaluator(StraightHeader(200.0), params);
  for (int k = 1; k <= ticks; ++k) {
    const double x = 10.0 + 0.25 * k;
    TickRecord tick = MakeTick(k, x, 0.0, 5.0);
    tick.emergency_vehicles_active.push_back({ActorId{9}, Pose2{{x - gap(k), 0.0}, 0.0}});
    evaluator.Update(tick);
  }
  return evaluator.Finish();
}

// The route ends (here at the tick limit) while the scenario still runs: Bench2Drive terminates
// the test then, and the ego is still ahead of the emergency vehicle.
TEST(YieldToEmergencyVehicle, StillRunningWhenTheRouteEndsIsJudgedThen) {
  const RouteRecord record = RunningYieldTest(5, 4, [](int) { return 8.0; });
  EXPECT_EQ(record.status, "Failed - TickRuntime");
  EXPECT_EQ(record.infractions.at("yield_emergency_vehicle_infractions"),
            std::vector<std::string>{"Agent failed to yield to an emergency vehicle"});
  EXPECT_DOUBLE_EQ(record.score_penalty, 0.7);
}

// Only the last update counts: behind the ego until tick 4, past it on tick 5 (the end).
TEST(YieldToEmergencyVehicle, PassedOnTheLastTickIsNoInfraction) {
  const RouteRecord record = RunningYieldTest(5, 4, [](int k) { return k < 5 ? 8.0 : -1.0; });
  EXPECT_EQ(record.status, "Failed - TickRuntime");
  EXPECT_TRUE(record.infractions.at("yield_emergency_vehicle_infractions").empty());
  EXPECT_DOUBLE_EQ(record.score_penalty, 1.0);
}

// Ticks after the route ended change nothing: the test was judged on the end tick.
TEST(YieldToEmergencyVehicle, TicksAfterTheEndAreIgnored) {
  const RouteRecord record = RunningYieldTest(8, 4, [](int k) { return k <= 5 ? 8.0 : -1.0; });
  EXPECT_EQ(record.infractions.at("yield_emergency_vehicle_infractions").size(), 1u);
}

// A test that ended with its scenario on tick 2 and no longer runs is not judged again.
TEST(YieldToEmergencyVehicle, AnEndedTestIsNotJudgedTwice) {
  RouteEvaluator evaluator(StraightHeader(100.0));
  TickRecord first = MakeTick(1, 10.0, 0.0, 5.0);
  first.emergency_vehicles_active.push_back({ActorId{9}, Pose2{{0.0, 0.0}, 0.0}});
  evaluator.Update(first);
  TickRecord second = MakeTick(2, 10.25, 0.0, 5.0);
  second.emergency_vehicle_checks.push_back({ActorId{9}, Pose2{{0.0, 0.0}, 0.0}});
  evaluator.Update(second);
  evaluator.Update(MakeTick(3, 10.5, 0.0, 5.0));
  EXPECT_EQ(evaluator.Finish().infractions.at("yield_emergency_vehicle_infractions").size(), 1u);
}

TEST(ScenarioTimeout, EachExpiredTimeoutIsPenalised) {
  RouteEvaluator evaluator(StraightHeader(100.0));
  TickRecord tick = MakeTick(1, 10.0, 0.0, 5.0);
  tick.scenario_timeouts = 2;
  evaluator.Update(tick);
  const RouteRecord record = evaluator.Finish();
  ASSERT_EQ(record.infractions.at("scenario_timeouts").size(), 2u);
  EXPECT_EQ(record.infractions.at("scenario_timeouts")[0], "Agent timed out a scenario");
  EXPECT_DOUBLE_EQ(record.score_penalty, 0.49);
}

// ActorBlockedTest is off while a ScenarioTimeout runs (ticks 1..1500), and switching it on
// again at tick 1501 restarts its clock: blocked once more than 60 s have passed since then.
TEST(Blocked, SuspendedWhileAScenarioTimeoutRuns) {
  RouteEvaluator evaluator(StraightHeader(100.0));
  for (int k = 1; k <= 2701; ++k) {
    TickRecord tick = MakeTick(k, 10.0, 0.0, 0.0);
    tick.blocked_test_active = k > 1500;
    ASSERT_EQ(evaluator.Update(tick), EndReason::kNone) << k;
  }
  EXPECT_EQ(evaluator.Update(MakeTick(2702, 10.0, 0.0, 0.0)), EndReason::kBlocked);
  EXPECT_EQ(evaluator.Finish().status, "Failed - Agent got blocked");
}

TEST(RouteTimeout, Bench2DrivesMinimumIsThreeHundredSeconds) {
  CriteriaParams params;
  params.blocked_time = 1e9;
  params.max_ticks = 1'000'000;
  RouteEvaluator evaluator(StraightHeader(100.0), params);
  // Standing still: the timeout stays at 300 s; elapsed = (tick - 1) x 0.05 s > 300 at 6002.
  for (int k = 1; k <= 6001; ++k) {
    ASSERT_EQ(evaluator.Update(MakeTick(k, 0.0, 0.0, 0.0)), EndReason::kNone) << k;
  }
  EXPECT_EQ(evaluator.Update(MakeTick(6002, 0.0, 0.0, 0.0)), EndReason::kRouteTimeout);
  const RouteRecord record = evaluator.Finish();
  EXPECT_EQ(record.status, "Failed - Agent timed out");
  EXPECT_EQ(record.infractions.at("route_timeout"), std::vector<std::string>{"Route timeout."});
}

TEST(DosProfile, RouteTimeoutIsPointEightSecondsPerMetrePlusFive) {
  // 100 m: int(0.8 x 100 + 5) = 85 s, reached at tick 1701 (elapsed (tick - 1) x 0.05 s).
  RouteEvaluator evaluator(StraightHeader(100.0), DosProfile());
  for (int k = 1; k <= 1700; ++k) {
    ASSERT_EQ(evaluator.Update(MakeTick(k, 10.0, 0.0, 1.0)), EndReason::kNone) << k;
  }
  EXPECT_EQ(evaluator.Update(MakeTick(1701, 10.0, 0.0, 1.0)), EndReason::kRouteTimeout);
  const RouteRecord record = evaluator.Finish();
  EXPECT_EQ(record.status, "Failed - Agent timed out");
  EXPECT_TRUE(record.infractions.at("min_speed_infractions").empty());  // no such test in DOS
}

TEST(DosProfile, BlockedAfterOneHundredEightySecondsAndNoTickLimit) {
  RouteEvaluator evaluator(StraightHeader(1000.0), DosProfile());  // timeout 805 s
  for (int k = 1; k <= 3600; ++k) {
    ASSERT_EQ(evaluator.Update(MakeTick(k, 10.0, 0.0, 0.0)), EndReason::kNone) << k;
  }
  EXPECT_EQ(evaluator.Update(MakeTick(3601, 10.0, 0.0, 0.0)), EndReason::kBlocked);
  EXPECT_EQ(DosProfile().scenario_trigger_distance, 1.5);
  EXPECT_EQ(Bench2DriveProfile().scenario_trigger_distance, 2.0);
}

TEST(Profiles, ByName) {
  EXPECT_EQ(ProfileByName("dos").blocked_time, 180.0);
  EXPECT_EQ(ProfileByName("bench2drive").blocked_time, 60.0);
  EXPECT_THROW(ProfileByName("carla"), InputError);
}

TEST(Details, EachInfractionHasItsTickAndPosition) {
  Trace trace{StraightHeader(100.0), testing::DriveStraight(0.0, 5.0, 100)};
  testing::AddContact(trace.ticks[40], 12, ActorKind::kVehicle);  // tick 41, x = 10
  RouteEvaluator evaluator(trace.header);
  for (const TickRecord& tick : trace.ticks) evaluator.Update(tick);
  bool found = false;
  for (const InfractionDetail& detail : evaluator.Details()) {
    if (detail.key != "collisions_vehicle") continue;
    found = true;
    EXPECT_EQ(detail.tick, 41);
    EXPECT_DOUBLE_EQ(detail.position.x, 10.0);
    EXPECT_DOUBLE_EQ(detail.coefficient, 0.6);
  }
  EXPECT_TRUE(found);
}

}  // namespace
}  // namespace loopbench::metrics
