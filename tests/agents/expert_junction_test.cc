// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// The expert's gap acceptance in closed loop on synthetic scenes: a straight route crossed at
// right angles by a flow of cars that keep their speed and never yield (Bench2Drive's
// ActorFlow). The ego is moved by a simple longitudinal model of its own here, so that what is
// asserted is what happens on the road: whether the ego gets across and whether it touches a
// car.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "expert_planner.h"
#include "expert_scene.h"

namespace loopbench::agents {
namespace {

constexpr double kDt = 0.05;        // s per tick, as the runner's 20 Hz
constexpr double kFlowX = 40.0;     // m: x of the flow lane's centre line
constexpr double kCarLength = 4.5;  // m
constexpr double kCarWidth = 1.9;   // m
constexpr double kEgoStart = 20.0;  // m: x of the ego's centre at the start

struct Outcome {
  bool collided{false};
  double crossed_at{-1.0};       ///< s when the ego's rear left the flow lane; < 0: never.
  double max_front{0.0};         ///< m: the furthest x the ego's front bumper reached.
  std::vector<double> stood_at;  ///< m: x of the ego's centre at each tick it stood still.
};

/// Runs the expert for `duration` s against a flow going +y along x = kFlowX at `flow_speed`
/// m/s, the cars' centres `spacing` m apart, the first `first_ahead` s from the ego's path;
/// the ego starts at x = `ego_start` m at `ego_speed` m/s. Cars appear at y = `source_y` m
/// (a flow's source; far off by default, as cars coming into view).
Outcome RunCrossing(double flow_speed, double spacing, double first_ahead, double duration,
                    double ego_start = kEgoStart, double ego_speed = 0.0,
                    const std::vector<StopSign>* stop_signs = nullptr, double source_y = -120.0) {
  test_scene::ExpertScene scene;
  scene.route = test_scene::StraightRoute(200);
  scene.observation.stop_signs = stop_signs;
  std::vector<ActorView>& actors = scene.actors;
  Observation& observation = scene.observation;

  ExpertPlanner expert;
  expert.Reset(0);
  double ego_x = ego_start;
  double ego_v = ego_speed;
  Outcome outcome;
  const double ego_half_length = observation.ego.length / 2.0;
  const double ego_half_width = observation.ego.width / 2.0;
  const double first_y = -first_ahead * flow_speed;
  for (int tick = 0; tick * kDt < duration; ++tick) {
    const double t = tick * kDt;
    // The flow: every car that has come out of its source, up to y = 60.
    actors.clear();
    for (int k = 0; k < 1000; ++k) {
      const double y = first_y - k * spacing + flow_speed * t;
      if (y < source_y) break;
      if (y > 60.0) continue;
      ActorView car;
      car.id = ActorId{static_cast<std::uint32_t>(k + 1)};
      car.pose = {{kFlowX, y}, std::numbers::pi / 2.0};
      car.velocity = {0.0, flow_speed};
      car.length = kCarLength;
      car.width = kCarWidth;
      actors.push_back(car);
      const bool overlap_x = std::abs(ego_x - kFlowX) < ego_half_length + kCarWidth / 2.0;
      const bool overlap_y = std::abs(y) < ego_half_width + kCarLength / 2.0;
      if (overlap_x && overlap_y) outcome.collided = true;
    }
    observation.tick = tick;
    observation.time = t;
    observation.ego.pose = {{ego_x, 0.0}, 0.0};
    observation.ego.velocity = {ego_v, 0.0};
    const VehicleControl control = expert.Step(observation);
    ego_v = std::max(ego_v + test_scene::EgoAcceleration(control, ego_v) * kDt, 0.0);
    ego_x += ego_v * kDt;
    outcome.max_front = std::max(outcome.max_front, ego_x + ego_half_length);
    if (ego_v < 0.05) outcome.stood_at.push_back(ego_x);
    if (outcome.crossed_at < 0.0 && ego_x - ego_half_length > kFlowX + kCarWidth / 2.0) {
      outcome.crossed_at = t;
    }
  }
  return outcome;
}

// Cars 5 s apart at 10 m/s leave a 4.3 s hole: enough to cross from a standstill at the edge,
// but not with the old rule's 1.2 s margins on either side and its slow drive-off.
TEST(ExpertJunction, CrossesAFlowThroughASufficientGapWithoutTouchingACar) {
  const Outcome outcome = RunCrossing(10.0, 50.0, 2.0, 30.0);
  EXPECT_FALSE(outcome.collided);
  EXPECT_GE(outcome.crossed_at, 0.0) << "never got across; front reached x = " << outcome.max_front;
  EXPECT_LT(outcome.crossed_at, 20.0);
}

// Cars 1.8 s apart at 10 m/s: about 1.1 s free where the ego crosses, less than it needs to
// get its whole length across even at speed. It must wait short of the lane, near it.
TEST(ExpertJunction, WaitsShortOfTheLaneWhenEveryGapIsTooShort) {
  const Outcome outcome = RunCrossing(10.0, 18.0, 2.0, 40.0);
  EXPECT_FALSE(outcome.collided);
  EXPECT_LT(outcome.crossed_at, 0.0);
  EXPECT_LT(outcome.max_front, kFlowX - kCarWidth / 2.0) << "entered the flow lane";
  EXPECT_GT(outcome.max_front, kFlowX - kCarWidth / 2.0 - 12.0) << "did not move up to the lane";
}

// Cars 3 s apart at 10 m/s leave about 2.3 s between one's tail and the next one's nose where
// the ego crosses: too little to get its length across from a standstill at the lane's edge
// with margins, enough from a run-up. The ego waits back from the lane for the stream, drives
// off in time and is across at speed without touching a car.
TEST(ExpertJunction, CrossesATightStreamFromARunUp) {
  const Outcome outcome = RunCrossing(10.0, 30.0, 2.0, 40.0);
  EXPECT_FALSE(outcome.collided);
  EXPECT_GE(outcome.crossed_at, 0.0) << "never got across; front reached x = " << outcome.max_front;
  for (const double x : outcome.stood_at) {
    EXPECT_LT(x + 2.45, kFlowX - kCarWidth / 2.0 - 5.0) << "waited at the edge";
  }
}

// The same stream just past a stop sign: the ego stands at the sign (not further back for its
// run-up, from where it would have to stop at the sign once more), then crosses from there.
TEST(ExpertJunction, WaitsForAStreamAtTheStopSignItMustStopAt) {
  const double stop_x = kFlowX - 7.0;  // where the ego's centre stands for the sign
  const std::vector<StopSign> signs{{"j/lane", {stop_x, 0.0}, {1.5, 1.75}}};
  const Outcome outcome = RunCrossing(10.0, 30.0, 2.0, 40.0, kEgoStart, 0.0, &signs);
  EXPECT_FALSE(outcome.collided);
  EXPECT_GE(outcome.crossed_at, 0.0) << "never got across; front reached x = " << outcome.max_front;
  ASSERT_FALSE(outcome.stood_at.empty());
  for (const double x : outcome.stood_at) {
    if (x > kEgoStart + 0.5) {
      EXPECT_NEAR(x, stop_x, 3.0) << "stood away from the sign";
    }
  }
}

// Driving up at speed with the cars timed so that it would meet one: it slows or stops
// rather than going on, and never touches a car.
TEST(ExpertJunction, DoesNotDriveIntoAFlowCarWhenArrivingAtSpeed) {
  // At 10 m/s from x = 0 the ego would be at the flow lane in about 4 s, as the first car.
  const Outcome outcome = RunCrossing(10.0, 24.0, 4.0, 20.0, 0.0, 10.0);
  EXPECT_FALSE(outcome.collided);
}

// A flow whose source is 15 m from the ego's path (1.5 s at 10 m/s), its cars 1.8 s apart:
// each car has crossed before the next one exists, and the gap behind it looks open. The
// expert takes the stream to go on at the headway it has seen: it never drives into the lane.
TEST(ExpertJunction, ExpectsTheNextCarOfAStreamBeforeItAppears) {
  const Outcome outcome = RunCrossing(10.0, 18.0, 1.0, 40.0, kEgoStart, 0.0, nullptr, -15.0);
  EXPECT_FALSE(outcome.collided);
  EXPECT_LT(outcome.max_front, kFlowX - kCarWidth / 2.0) << "entered the flow lane";
  // Nor does it creep up to the lane in false starts, losing the run-up a gap would need
  // (without the stream it stood with its front 0.2 m from the lane).
  ASSERT_FALSE(outcome.stood_at.empty());
  for (const double x : outcome.stood_at) {
    EXPECT_LT(x + 2.45, kFlowX - kCarWidth / 2.0 - 2.0) << "crept up to the lane";
  }
}

// The same stream 3.3 s apart leaves room enough: the expert still gets across.
TEST(ExpertJunction, CrossesAStreamFromANearSourceThroughGapsLargeEnough) {
  const Outcome outcome = RunCrossing(10.0, 33.0, 1.0, 40.0, kEgoStart, 0.0, nullptr, -15.0);
  EXPECT_FALSE(outcome.collided);
  EXPECT_GE(outcome.crossed_at, 0.0) << "never got across; front reached x = " << outcome.max_front;
}

// Where the next car of a stream is expected: the shortest headway seen after the newest, on
// the path its cars took; at once when it is overdue; not at all once the stream has paused
// longer than it ever did.
TEST(ExpertGap, AStreamsNextCarIsExpectedAShortestHeadwayAfterItsNewest) {
  expert::Stream stream;
  stream.cars = 3;
  stream.newest_time = 10.0;
  stream.min_headway = 2.0;
  stream.max_headway = 3.0;
  // Its cars cover route arcs 30..35 from 1.5 s to 1.7 s after appearing.
  stream.profile.assign(18, {1e18, -1e18});
  for (size_t k = 15; k <= 17; ++k) stream.profile[k] = {30.0, 35.0};
  const auto soon = expert::StreamOccupancies(stream, 10.5, 6.0, 1.0);
  ASSERT_FALSE(soon.empty());
  EXPECT_NEAR(soon.front().time, 1.5 + 1.5, 1e-9);  // appears at 12.0, covers from 13.5
  EXPECT_EQ(soon.front().low, 30.0);
  EXPECT_EQ(soon.front().high, 35.0);
  EXPECT_NEAR(soon[3].time, 1.5 + 2.0 + 1.5, 1e-9);  // and the one after, 2 s later
  const auto overdue = expert::StreamOccupancies(stream, 12.5, 6.0, 1.0);
  ASSERT_FALSE(overdue.empty());
  EXPECT_NEAR(overdue.front().time, 1.5, 1e-9);                            // may appear any moment
  EXPECT_TRUE(expert::StreamOccupancies(stream, 14.5, 6.0, 1.0).empty());  // paused 4.5 s
  stream.cars = 1;                                                         // no headway seen yet
  EXPECT_TRUE(expert::StreamOccupancies(stream, 10.5, 6.0, 1.0).empty());
}

// The drive-offs are weighed by how much time they leave around each actor: exactly the
// margin below which the acceptance sees a conflict.
TEST(ExpertGap, TimeClearanceIsTheMarginAtWhichAConflictAppears) {
  expert::GoProfile cruise;  // 5 m/s from arc 0 for 8 s
  for (int i = 0; i <= 80; ++i) cruise.arc.push_back(0.5 * i);
  // The ego's centre is over arcs 9..11 from 1.8 s to 2.2 s; the actor covers them at 3 s.
  const std::vector<expert::PathOccupancy> later{{3.0, 9.0, 11.0}};
  EXPECT_NEAR(expert::TimeClearance(later, cruise), 0.8, 1e-6);
  EXPECT_LT(expert::FirstConflict(later, cruise, 0.7), 0.0);
  EXPECT_NEAR(expert::FirstConflict(later, cruise, 0.9), 3.0, 1e-9);
  const std::vector<expert::PathOccupancy> meeting{{2.0, 9.0, 11.0}};
  EXPECT_EQ(expert::TimeClearance(meeting, cruise), 0.0);
  EXPECT_EQ(expert::TimeClearance({}, cruise), 1e9);
}

}  // namespace
}  // namespace loopbench::agents
