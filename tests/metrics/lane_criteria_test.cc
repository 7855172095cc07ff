// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// OutsideRouteLanesTest and RunningStopTest on synthetic traces with hand-derived values.
#include <functional>
#include <numbers>

#include <gtest/gtest.h>

#include "loopbench/metrics/criteria.h"

#include "trace_builders.h"

namespace loopbench::metrics {
namespace {

using testing::MakeTick;
using testing::StraightHeader;

constexpr double kPi = std::numbers::pi;

/// Lane facts of an ego on lane `lane` (heading `heading`), `distance` m from its centre.
LaneFacts Facts(int lane, double heading, double distance, bool junction = false) {
  LaneFacts facts;
  facts.known = true;
  facts.driving_lane = lane;
  facts.driving_heading = heading;
  facts.driving_distance = distance;
  facts.driving_width = 4.0;  // half width + 0.5 m = 2.5 m allowed
  facts.driving_in_junction = junction;
  return facts;
}

/// The ego at x = 0.25 k m (k = 1..ticks, 5 m/s along +x), lane facts from `facts(x)`.
RouteEvaluator Drive(int ticks, const std::function<LaneFacts(double)>& facts,
                     const std::function<bool(double)>& wrong_direction_test = nullptr) {
  RouteEvaluator evaluator(StraightHeader(100.0));
  for (int k = 1; k <= ticks; ++k) {
    const double x = 0.25 * k;
    TickRecord tick = MakeTick(k, x, 0.0, 5.0);
    tick.lane = facts(x);
    if (wrong_direction_test) tick.wrong_direction_test_active = wrong_direction_test(x);
    EXPECT_EQ(evaluator.Update(tick), EndReason::kNone) << k;
  }
  return evaluator;
}

// Off-road for 20 < x <= 40: route points 20..39 are passed (at x = i + 0.25) while outside,
// so 20 m of the 79 m travelled (points 1..79 passed by x = 80).
TEST(OutsideRouteLanes, OffRoadShareOfTheCompletedRoute) {
  const RouteEvaluator evaluator =
      Drive(320, [](double x) { return Facts(1, 0.0, x > 20.0 && x <= 40.0 ? 3.0 : 0.2); });
  const RouteRecord record = evaluator.Finish();
  ASSERT_EQ(record.infractions.at("outside_route_lanes").size(), 1u);
  EXPECT_EQ(record.infractions.at("outside_route_lanes")[0],
            "Agent went outside its route lanes for about 20.0 meters (25.32% of the completed "
            "route)");
  EXPECT_DOUBLE_EQ(record.score_route, 79.0);
  EXPECT_DOUBLE_EQ(record.score_penalty, 0.746835);  // 1 - 20/79
  EXPECT_DOUBLE_EQ(record.score_composed, 59.0);
  EXPECT_EQ(record.status, "Failed");
}

TEST(OutsideRouteLanes, TheAllowedDistanceIsHalfTheWidthPlusHalfAMetre) {
  const RouteRecord at_bound = Drive(320, [](double) { return Facts(1, 0.0, 2.5); }).Finish();
  EXPECT_TRUE(at_bound.infractions.at("outside_route_lanes").empty());
  const RouteRecord beyond = Drive(320, [](double) { return Facts(1, 0.0, 2.5001); }).Finish();
  EXPECT_EQ(beyond.infractions.at("outside_route_lanes").size(), 1u);
  EXPECT_DOUBLE_EQ(beyond.score_penalty, 0.0);  // everything driven was outside
}

TEST(OutsideRouteLanes, ACloserParkingLaneCounts) {
  const RouteRecord record = Drive(320, [](double) {
                               LaneFacts facts = Facts(1, 0.0, 3.0);
                               facts.parking_distance = 1.0;
                               facts.parking_width = 2.0;  // allowed 1.5 m
                               return facts;
                             }).Finish();
  EXPECT_TRUE(record.infractions.at("outside_route_lanes").empty());
}

LaneFacts OppositeLaneBetween20And40(double x) {
  return x > 20.0 && x <= 40.0 ? Facts(2, kPi, 0.3) : Facts(1, 0.0, 0.3);
}

TEST(OutsideRouteLanes, WrongDirectionLaneCounts) {
  const RouteRecord record = Drive(320, OppositeLaneBetween20And40).Finish();
  ASSERT_EQ(record.infractions.at("outside_route_lanes").size(), 1u);
  EXPECT_DOUBLE_EQ(record.score_penalty, 0.746835);
}

TEST(OutsideRouteLanes, OvertakingScenarioSwitchesWrongDirectionOff) {
  const RouteRecord record = Drive(320, OppositeLaneBetween20And40, [](double x) {
                               return !(x > 15.0 && x <= 45.0);
                             }).Finish();
  EXPECT_TRUE(record.infractions.at("outside_route_lanes").empty());
}

// In a junction (20 < x <= 30) nothing counts; leaving it onto a lane pointing against the ego
// (30 < x <= 40) is wrong: points 30..39, 10 m of 79.
TEST(OutsideRouteLanes, JunctionsAreExemptButTheirExitIsChecked) {
  const RouteRecord record = Drive(320, [](double x) {
                               if (x > 20.0 && x <= 30.0) return Facts(5, kPi, 0.3, true);
                               if (x > 30.0 && x <= 40.0) return Facts(6, kPi, 0.3);
                               return Facts(1, 0.0, 0.3);
                             }).Finish();
  ASSERT_EQ(record.infractions.at("outside_route_lanes").size(), 1u);
  EXPECT_EQ(record.infractions.at("outside_route_lanes")[0],
            "Agent went outside its route lanes for about 10.0 meters (12.66% of the completed "
            "route)");
  EXPECT_DOUBLE_EQ(record.score_penalty, 0.873418);  // 1 - 10/79
}

// ---- stop signs ---------------------------------------------------------------------------

/// A stop sign at x = 50 with a 2 m x 4 m trigger volume (x 1.2: 48.8 < x < 51.2).
TraceHeader StopHeader() {
  TraceHeader header = StraightHeader(100.0);
  header.stop_signs.push_back({"7", {50.0, 0.0}, {1.0, 2.0}});
  return header;
}

/// The ego's lane point and 8 points 0.5 m ahead, as the runner fills them within 4 m.
LaneFacts StopFacts(double x, double lane_heading = 0.0) {
  LaneFacts facts = Facts(1, lane_heading, 0.0);
  if (std::abs(x - 50.0) <= 4.0) {
    for (int i = 0; i <= 8; ++i) facts.lookahead.push_back({x + 0.5 * i, 0.0});
  }
  return facts;
}

RouteRecord DriveThroughStop(const std::function<double(double)>& speed_at, double lane_heading,
                             double ego_heading = 0.0) {
  RouteEvaluator evaluator(StopHeader());
  double x = 30.0;
  for (int k = 1; x < 70.0; ++k) {
    const double speed = speed_at(x);
    TickRecord tick = MakeTick(k, x, 0.0, speed, ego_heading);
    // Keep moving along +x even when the ego heading is reversed (tests the lane direction).
    tick.ego.pose.heading = ego_heading;
    tick.lane = StopFacts(x, lane_heading);
    evaluator.Update(tick);
    x += std::max(speed, 0.5) * kTickSeconds;
  }
  return evaluator.Finish();
}

TEST(StopSign, DrivingThroughWithoutStoppingIsOneInfraction) {
  const RouteRecord record = DriveThroughStop([](double) { return 5.0; }, 0.0);
  ASSERT_EQ(record.infractions.at("stop_infraction").size(), 1u);
  EXPECT_EQ(record.infractions.at("stop_infraction")[0],
            "Agent ran a stop with id=7 at (x=50.0, y=0.0, z=0.0)");
  EXPECT_DOUBLE_EQ(record.score_penalty, 0.8);
}

TEST(StopSign, StoppingInTheAreaIsFine) {
  // Below 0.1 m/s for a moment at 48 < x < 48.5, where the look-ahead reaches the volume.
  const RouteRecord record =
      DriveThroughStop([](double x) { return x > 48.0 && x < 48.5 ? 0.05 : 5.0; }, 0.0);
  EXPECT_TRUE(record.infractions.at("stop_infraction").empty());
  EXPECT_DOUBLE_EQ(record.score_penalty, 1.0);
}

TEST(StopSign, DrivingAgainstTheLaneIsIgnored) {
  const RouteRecord record = DriveThroughStop([](double) { return 5.0; }, kPi);
  EXPECT_TRUE(record.infractions.at("stop_infraction").empty());
}

}  // namespace
}  // namespace loopbench::metrics
