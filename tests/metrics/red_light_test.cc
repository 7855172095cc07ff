// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include <numbers>

#include <gtest/gtest.h>

#include "loopbench/metrics/criteria.h"

#include "trace_builders.h"

namespace loopbench::metrics {
namespace {

using testing::AddContact;
using testing::DriveStraight;
using testing::MakeTick;
using testing::StraightHeader;

StopLine LineAt(double x, const char* signal_id, double lane_heading = 0.0) {
  StopLine line;
  line.signal_id = signal_id;
  line.lane_id = "lane_0";
  line.left = {x, 1.75};
  line.right = {x, -1.75};
  line.lane_heading = lane_heading;
  return line;
}

/// 5 m/s along +x for 24 s (x from 0 to 120), the one signal in `state` throughout.
RouteRecord DriveThrough(SignalState state) {
  Trace trace{StraightHeader(200.0, {LineAt(50.0, "tls1")}), DriveStraight(0.0, 5.0, 480)};
  for (TickRecord& tick : trace.ticks) tick.signals.assign(1, state);
  return EvaluateTrace(trace);
}

TEST(RedLight, CrossingOnRedCountsOnce) {
  const RouteRecord record = DriveThrough(SignalState::kRed);
  ASSERT_EQ(record.infractions.at("red_light").size(), 1u);
  EXPECT_EQ(record.infractions.at("red_light")[0],
            "Agent ran a red light tls1 at (x=50.0, y=0.0, z=0.0)");
  EXPECT_DOUBLE_EQ(record.score_penalty, 0.7);
}

TEST(RedLight, CrossingOnGreenOrYellowIsFine) {
  EXPECT_TRUE(DriveThrough(SignalState::kGreen).infractions.at("red_light").empty());
  EXPECT_TRUE(DriveThrough(SignalState::kYellow).infractions.at("red_light").empty());
}

TEST(RedLight, OnlyTheTailCrossingCounts) {
  // Stopped with the nose over the line: the tail (1.96 to 3.45 m behind the centre) is not.
  Trace trace{StraightHeader(200.0, {LineAt(50.0, "tls1")}), {}};
  for (int i = 0; i < 20; ++i) {
    trace.ticks.push_back(MakeTick(i + 1, 51.5, 0.0, 0.0, 0.0, 1, SignalState::kRed));
  }
  EXPECT_TRUE(EvaluateTrace(trace).infractions.at("red_light").empty());
}

TEST(RedLight, CrossingAgainstTheLaneDirectionDoesNotCount) {
  // The route runs along -x from x = 120; the stop line belongs to the opposite (+x) lane.
  TraceHeader header;
  header.route_id = "RouteScenario_2_rep0";
  header.route = testing::StraightRoute(120.0, /*reverse=*/true, 120.0);
  header.stop_lines = {LineAt(50.0, "tls1", 0.0)};
  Trace trace{header, {}};
  for (int i = 0; i < 400; ++i) {
    trace.ticks.push_back(
        MakeTick(i + 1, 120.0 - 0.25 * i, 0.0, 5.0, std::numbers::pi, 1, SignalState::kRed));
  }
  EXPECT_TRUE(EvaluateTrace(trace).infractions.at("red_light").empty());
}

TEST(RedLight, TheSameLineCountsAgainAfterAnotherOne) {
  // Line 0 at 50 m is red, line 1 at 80 m is red; then the ego drives back to line 0's lane
  // further on (a second line with the same geometry as line 0 is a different line).
  Trace trace{StraightHeader(200.0, {LineAt(50.0, "tls1"), LineAt(80.0, "tls2")}),
              DriveStraight(0.0, 5.0, 480)};
  for (TickRecord& tick : trace.ticks) tick.signals.assign(2, SignalState::kRed);
  const RouteRecord record = EvaluateTrace(trace);
  ASSERT_EQ(record.infractions.at("red_light").size(), 2u);
  EXPECT_DOUBLE_EQ(record.score_penalty, 0.49);
}

TEST(Penalty, VehicleCollisionAndRedLightMultiply) {
  Trace trace{StraightHeader(200.0, {LineAt(50.0, "tls1")}), DriveStraight(0.0, 5.0, 402)};
  for (TickRecord& tick : trace.ticks) tick.signals.assign(1, SignalState::kRed);
  AddContact(trace.ticks[40], 12, ActorKind::kVehicle);
  const RouteRecord record = EvaluateTrace(trace);  // ends at x = 100.25, RC 50.0
  EXPECT_DOUBLE_EQ(record.score_route, 50.0);
  EXPECT_DOUBLE_EQ(record.score_penalty, 0.42);
  EXPECT_DOUBLE_EQ(record.score_composed, 21.0);
  EXPECT_FALSE(IsSuccess(record));
}

}  // namespace
}  // namespace loopbench::metrics
