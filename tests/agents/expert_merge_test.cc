// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// The expert's merging in closed loop on synthetic scenes: an on-ramp joining a lane that
// carries a flow of cars which keep their speed and never yield (Bench2Drive's ActorFlow), and
// a car cutting into the ego's lane. The ego moves along its route by a simple longitudinal
// model of its own, so what is asserted is what happens on the road: whether the ego gets in
// and whether it touches a car (footprints tested as oriented rectangles).
#include "expert_merge.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <vector>

#include <gtest/gtest.h>

#include "expert_planner.h"
#include "expert_scene.h"

namespace loopbench::agents {
namespace {

constexpr double kDt = 0.05;          // s per tick, as the runner's 20 Hz
constexpr double kCarLength = 4.5;    // m
constexpr double kCarWidth = 1.9;     // m
constexpr double kRampLength = 60.0;  // m of x over which the ramp comes up to the lane
constexpr double kRampOffset = 15.0;  // m the ramp starts to the right of the lane

/// Whether two rectangles (centre, heading, length, width) overlap (separating axes).
bool Overlap(const Pose2& a, double a_length, double a_width, const Pose2& b, double b_length,
             double b_width) {
  const std::array<Vec2, 4> axes{a.Forward(), a.Left(), b.Forward(), b.Left()};
  const Vec2 d = b.position - a.position;
  for (const Vec2& axis : axes) {
    const double ra = std::abs(Dot(a.Forward(), axis)) * a_length / 2.0 +
                      std::abs(Dot(a.Left(), axis)) * a_width / 2.0;
    const double rb = std::abs(Dot(b.Forward(), axis)) * b_length / 2.0 +
                      std::abs(Dot(b.Left(), axis)) * b_width / 2.0;
    if (std::abs(Dot(d, axis)) > ra + rb) return false;
  }
  return true;
}

/// Whether the ego, at `pose`, touches any of `actors`.
bool TouchesAny(const Pose2& pose, const EgoState& ego, const std::vector<ActorView>& actors) {
  return std::any_of(actors.begin(), actors.end(), [&](const ActorView& car) {
    return Overlap(pose, ego.length, ego.width, car.pose, car.length, car.width);
  });
}

/// Puts the ego at `pose`, moving forward at `speed` m/s, at tick `tick`, and steps the expert.
VehicleControl StepAt(ExpertPlanner& expert, Observation& observation, int tick, const Pose2& pose,
                      double speed) {
  observation.tick = tick;
  observation.time = tick * kDt;
  observation.ego.pose = pose;
  observation.ego.velocity = pose.Forward() * speed;
  return expert.Step(observation);
}

/// A route along +x at y = 0, from x = -50 to 400; with `ramp`, its first part is an on-ramp
/// coming up from y = -kRampOffset (y = -offset (1 - x / kRampLength)^2, tangent to the lane
/// where it joins).
DenseRoute MakeRoute(bool ramp) {
  DenseRoute route;
  std::vector<Vec2> line;
  for (double x = ramp ? 0.0 : -50.0; x <= 400.0; x += 0.5) {
    const double u = std::max(1.0 - x / kRampLength, 0.0);
    line.push_back({x, ramp ? -kRampOffset * u * u : 0.0});
  }
  for (size_t i = 0; i < line.size(); ++i) {
    const Vec2 d = line[std::min(i + 1, line.size() - 1)] - line[i == 0 ? 0 : i - 1];
    route.points.push_back({{line[i], std::atan2(d.y, d.x)}, RoadOption::kLaneFollow, false, 25.0});
  }
  return route;
}

struct Outcome {
  bool collided{false};
  double max_front_x{-1e9};  ///< m: the furthest x the ego's front bumper reached.
  double end_x{0.0};         ///< m: x of the ego's centre at the end.
  double min_speed{1e9};     ///< m/s over the run.
};

/// The other cars at time t (s).
using Traffic = std::function<std::vector<ActorView>(double t)>;

/// Runs the expert for `duration` s along `route` from arc `start` m at `speed` m/s among
/// `traffic`.
Outcome RunMerge(const DenseRoute& route, const Traffic& traffic, double start, double speed,
                 double duration, const ExpertParams& params = {}) {
  std::vector<double> arc(route.points.size(), 0.0);
  for (size_t i = 1; i < arc.size(); ++i) {
    arc[i] =
        arc[i - 1] + Distance(route.points[i - 1].pose.position, route.points[i].pose.position);
  }
  const auto pose_at = [&](double s) {
    const size_t i = std::min<size_t>(
        static_cast<size_t>(std::lower_bound(arc.begin(), arc.end(), s) - arc.begin()),
        arc.size() - 1);
    return route.points[i].pose;
  };
  test_scene::ExpertScene scene;
  scene.route = route;
  std::vector<ActorView>& actors = scene.actors;
  Observation& observation = scene.observation;
  ExpertPlanner expert(params);
  expert.Reset(0);
  double s = start;
  double v = speed;
  Outcome outcome;
  for (int tick = 0; tick * kDt < duration; ++tick) {
    const double t = tick * kDt;
    actors = traffic(t);
    const Pose2 pose = pose_at(s);
    if (TouchesAny(pose, observation.ego, actors)) outcome.collided = true;
    const VehicleControl control = StepAt(expert, observation, tick, pose, v);
    v = std::max(v + test_scene::EgoAcceleration(control, v) * kDt, 0.0);
    s += v * kDt;
    outcome.max_front_x =
        std::max(outcome.max_front_x, pose.ToWorld({observation.ego.length / 2.0, 0.0}).x);
    outcome.min_speed = std::min(outcome.min_speed, v);
  }
  outcome.end_x = pose_at(s).position.x;
  return outcome;
}

ActorView Car(std::uint32_t id, Vec2 position, double heading, double speed) {
  ActorView car;
  car.id = ActorId{id};
  car.pose = {position, heading};
  car.velocity = Vec2{std::cos(heading), std::sin(heading)} * speed;
  car.length = kCarLength;
  car.width = kCarWidth;
  return car;
}

/// A flow along y = 0 at `speed` m/s, cars `spacing` m apart (centres), one at x = `phase` m
/// at t = 0, every car in x in [-150, 400].
Traffic Flow(double speed, double spacing, double phase) {
  return [=](double t) {
    std::vector<ActorView> cars;
    for (int k = -20; k < 200; ++k) {
      const double x = phase - k * spacing + speed * t;
      if (x < -150.0 || x > 400.0) continue;
      cars.push_back(Car(static_cast<std::uint32_t>(k + 100), {x, 0.0}, 0.0, speed));
    }
    return cars;
  };
}

// Cars 32 m apart at 10 m/s leave gaps of 27.5 m: room for the ego with a short headway
// either side. The ego comes up the ramp, matches their speed and slots in without touching
// one. (Without the merge the expert takes the flow for crossing traffic that never leaves a
// long enough hole, and waits at the end of the ramp for good.)
TEST(ExpertMerge, MergesIntoAGapThatExists) {
  const Outcome outcome = RunMerge(MakeRoute(true), Flow(10.0, 32.0, 20.0), 0.0, 8.0, 40.0);
  EXPECT_FALSE(outcome.collided);
  EXPECT_GT(outcome.end_x, 200.0) << "did not get into the lane";
}

// Cars 9 m apart (4.5 m between bumpers, less than the ego's length): there is no gap. The
// ego must wait on the ramp before the lane and touch nothing.
TEST(ExpertMerge, DoesNotMergeIntoAGapThatDoesNotExist) {
  const Outcome outcome = RunMerge(MakeRoute(true), Flow(8.0, 9.0, 20.0), 0.0, 8.0, 30.0);
  EXPECT_FALSE(outcome.collided);
  // Where the ramp's edge meets the lane's: |y| of the ramp < the two half widths.
  EXPECT_LT(outcome.max_front_x, 40.0) << "went into the lane";
}

// A car in the lane to the right, its centre 10 m ahead of the ego's, slower (80 % of the
// ego's speed, as HighwayCutIn's), moves into the ego's lane over 1.5 s. The ego lets it in:
// it slows below the car's speed and never touches it.
TEST(ExpertMerge, LetsACutInCarInWithoutContact) {
  constexpr double kEgoSpeed = 14.0;
  constexpr double kCarSpeed = 0.8 * kEgoSpeed;
  constexpr double kStart = 0.5;   // s in its lane
  constexpr double kChange = 1.5;  // s of lane change
  constexpr double kLane = 3.5;    // m
  constexpr double kAhead = 10.0;  // m of its centre ahead of the ego's at the start
  const Traffic cut_in = [=](double t) {
    const double x = kAhead + kCarSpeed * t;
    double y = -kLane;
    double heading = 0.0;
    if (t > kStart) {
      const double f = std::min((t - kStart) / kChange, 1.0);
      y = -kLane * (1.0 - f);
      if (f < 1.0) heading = std::atan2(kLane / kChange, kCarSpeed);
    }
    return std::vector<ActorView>{Car(7, {x, y}, heading, kCarSpeed)};
  };
  const Outcome outcome = RunMerge(MakeRoute(false), cut_in, 50.0, kEgoSpeed, 12.0);
  EXPECT_FALSE(outcome.collided);
  EXPECT_LT(outcome.min_speed, kCarSpeed);
}

/// A route that comes up from the south along x = -10 and turns right (radius 10 m) into the
/// road along y = 0, heading +x, to x = 400; speed limit `limit` m/s throughout.
DenseRoute MakeRightTurn(double limit) {
  constexpr double kRadius = 10.0;
  std::vector<Vec2> line;
  for (double y = -50.0; y < -kRadius; y += 0.5) line.push_back({-kRadius, y});
  for (double a = 0.0; a < std::acos(-1.0) / 2.0; a += 0.05) {
    line.push_back({-kRadius * std::cos(a), -kRadius + kRadius * std::sin(a)});
  }
  for (double x = 0.0; x <= 400.0; x += 0.5) line.push_back({x, 0.0});
  DenseRoute route;
  for (size_t i = 0; i < line.size(); ++i) {
    const Vec2 d = line[std::min(i + 1, line.size() - 1)] - line[i == 0 ? 0 : i - 1];
    route.points.push_back(
        {{line[i], std::atan2(d.y, d.x)}, RoadOption::kLaneFollow, false, limit});
  }
  return route;
}

// A right turn into a flow faster (12 m/s) than the route's limit (7 m/s), 45 m apart (a 3.4 s
// headway) and never braking (SignalizedJunctionRightTurn's). Checked at the limit, every gap
// would be caught up from behind, and the ego waited at the turn for good; a driver turns in
// behind one car and keeps ahead of the next at the flow's speed, touching none.
TEST(ExpertMerge, TurnsIntoAFlowFasterThanTheLimit) {
  const Outcome outcome = RunMerge(MakeRightTurn(7.0), Flow(12.0, 45.0, 0.0), 0.0, 0.0, 40.0);
  EXPECT_FALSE(outcome.collided);
  EXPECT_GT(outcome.end_x, 150.0) << "did not turn into the flow";
}

// The gap choice itself: with a car closing behind at the merge point too soon for the ego to
// get up to speed in front of it, the ego takes the gap behind that car.
TEST(ExpertMerge, ChoosesTheGapBehindACarItCannotBeatToTheMergePoint) {
  expert::MergeSituation situation;
  situation.ego_arc = 0.0;
  situation.ego_speed = 2.0;
  situation.merge_arc = 20.0;
  situation.top_speed = 20.0;
  std::vector<expert::FlowCar> cars;
  cars.push_back({ActorId{1}, 60.0, 15.0, 4.5});  // far ahead
  cars.push_back({ActorId{2}, 5.0, 15.0, 4.5});   // reaches the merge point in 1 s
  const expert::MergeGap gap = expert::ChooseGap(cars, situation);
  EXPECT_EQ(gap.front, ActorId{2});
  EXPECT_TRUE(gap.rear.is_null());
  // Far enough back, the same car leaves time to get in ahead of it.
  cars[1].arc = -120.0;
  EXPECT_EQ(expert::ChooseGap(cars, situation).front, ActorId{1});
}

// --- Lane changes the route makes (HoldLaneChange) ---------------------------------------------

/// A straight road along +x; the route starts in the lane at y = 0 and moves `shift` m sideways
/// (negative: right) over the metres [0, `over`], as Bench2Drive's routes slant across lanes
/// with the lane's heading kept, then runs on to x = `length`.
DenseRoute LaneChangeRoute(double shift, double over, double length, double limit = 25.0) {
  DenseRoute route;
  for (double x = 0.0; x <= length; x += 1.0) {
    const double y = shift * std::clamp(x / over, 0.0, 1.0);
    route.points.push_back({{{x, y}, 0.0}, RoadOption::kLaneFollow, false, limit});
  }
  return route;
}

struct LaneOutcome {
  bool collided{false};
  double end_x{0.0};  ///< m: where the ego's centre is at the end.
  double end_y{0.0};
};

/// Runs the expert for `duration` s from (x0, 0) at `speed` m/s among `traffic`, the ego moved
/// by a kinematic bicycle model on the steer and the same longitudinal model as RunMerge.
LaneOutcome RunLaneChange(const DenseRoute& route, const Traffic& traffic, double x0, double speed,
                          double duration) {
  test_scene::ExpertScene scene;
  scene.route = route;
  Observation& observation = scene.observation;
  ExpertPlanner expert;
  expert.Reset(0);
  Pose2 pose{{x0, 0.0}, 0.0};
  double v = speed;
  LaneOutcome outcome;
  for (int tick = 0; tick * kDt < duration; ++tick) {
    const double t = tick * kDt;
    scene.actors = traffic(t);
    if (TouchesAny(pose, observation.ego, scene.actors)) outcome.collided = true;
    const VehicleControl control = StepAt(expert, observation, tick, pose, v);
    v = std::max(v + test_scene::EgoAcceleration(control, v) * kDt, 0.0);
    const double wheel = -control.steer * kMaxSteerAngle;  // CARLA's steer: positive right
    pose.heading += v / kWheelbase * std::tan(wheel) * kDt;
    pose.position = pose.position + pose.Forward() * (v * kDt);
  }
  outcome.end_x = pose.position.x;
  outcome.end_y = pose.position.y;
  return outcome;
}

/// A flow of scenario cars (they never yield) along y = `y` at `speed` m/s, `spacing` m apart.
Traffic LaneFlow(double y, double speed, double spacing, double phase) {
  return [=](double t) {
    std::vector<ActorView> cars;
    std::uint32_t id = 100;
    for (double x = phase - 400.0; x < 600.0; x += spacing) {
      const double at = x + speed * t;
      if (at > -150.0 && at < 600.0) cars.push_back(Car(id, {at, y}, 0.0, speed));
      ++id;
    }
    return cars;
  };
}

TEST(ExpertLaneChange, FindsTheRoutesLaneChanges) {
  const DenseRoute route = LaneChangeRoute(-7.5, 20.0, 200.0);
  const std::vector<expert::RouteLaneChange> changes = expert::FindLaneChanges(route);
  ASSERT_EQ(changes.size(), 1U);  // two lanes at once are one change
  EXPECT_NEAR(changes[0].shift, -7.5, 0.1);
  EXPECT_LE(changes[0].start, 1U);
  EXPECT_GE(changes[0].end, 19U);
  EXPECT_LE(changes[0].end, 21U);
  // A gentle bend is no lane change.
  EXPECT_TRUE(expert::FindLaneChanges(LaneChangeRoute(-1.0, 100.0, 200.0)).empty());
}

TEST(ExpertLaneChange, GapCheckSeesTheCarsBesideAndBehind) {
  expert::LaneChangeManoeuvre m;
  m.ego_s = 0.0;
  m.ego_speed = 12.0;
  m.shift = -3.5;
  m.distance = 40.0;
  m.top_speed = 12.0;
  expert::LaneCar car;
  car.id = ActorId{1};
  car.d = -3.5;
  car.speed = 12.0;
  car.s = 30.0;  // well ahead at the same speed
  EXPECT_TRUE(expert::LaneChangeIsClear({car}, m));
  car.s = 2.0;  // beside the ego
  EXPECT_FALSE(expert::LaneChangeIsClear({car}, m));
  car.s = -25.0;  // behind, but 8 m/s faster: it closes in while the ego is across
  car.speed = 20.0;
  EXPECT_FALSE(expert::LaneChangeIsClear({car}, m));
  car.yields = true;  // the same car braking for the ego still must not be cut off this close
  car.s = -8.0;
  EXPECT_FALSE(expert::LaneChangeIsClear({car}, m));
}

TEST(ExpertLaneChange, LinesUpWithTheGapItCanReach) {
  // Flow cars at 15 m/s, centres 30 m apart; the ego slower, beside one of them.
  std::vector<expert::LaneCar> cars;
  for (int k = 0; k < 5; ++k) {
    expert::LaneCar car;
    car.id = ActorId{static_cast<std::uint32_t>(k + 1)};
    car.s = 60.0 - 30.0 * k;
    car.speed = 15.0;
    cars.push_back(car);
  }
  const expert::LaneSlot slot = expert::ChooseLaneSlot(cars, 0.0, 9.0, 4.9);
  ASSERT_TRUE(slot.found);
  // Matching 15 m/s from 9 m/s at 1.5 m/s^2 the flow moves 12 m ahead of the ego: the gap whose
  // middle is then nearest is the one behind the ego (middle at -15 m now).
  EXPECT_NEAR(slot.s, -15.0, 1.0);
  EXPECT_NEAR(slot.speed, 15.0, 1e-9);
  EXPECT_LT(std::abs(expert::SlotError(slot, 0.0, 9.0)), 5.0);
}

// HighwayExit: the route crosses the flow's lane in its first 20 m; the ego starts standing
// beside a flow at 13 m/s (cars 30 m apart, which never brake). It holds its lane, matches the
// flow and moves across into a gap, without contact. (Before, it drove the route's slant at once
// into the flow, or waited at the start for a hole it could not use from a standstill.)
TEST(ExpertLaneChange, HoldsItsLaneThenMovesAcrossIntoAGap) {
  const DenseRoute route = LaneChangeRoute(-3.5, 20.0, 600.0);
  const LaneOutcome outcome = RunLaneChange(route, LaneFlow(-3.5, 13.0, 30.0, 7.0), 0.0, 0.0, 30.0);
  EXPECT_FALSE(outcome.collided);
  EXPECT_NEAR(outcome.end_y, -3.5, 0.5);  // across in the new lane
  EXPECT_GT(outcome.end_x, 250.0);        // and on its way (no wait for good)
}

// With the new lane empty the route's own change is driven as it is.
TEST(ExpertLaneChange, TakesTheRoutesChangeWhenTheLaneIsFree) {
  const DenseRoute route = LaneChangeRoute(-3.5, 20.0, 200.0);
  const LaneOutcome outcome = RunLaneChange(
      route, [](double) { return std::vector<ActorView>{}; }, 0.0, 0.0, 10.0);
  EXPECT_FALSE(outcome.collided);
  EXPECT_NEAR(outcome.end_y, -3.5, 0.3);
  EXPECT_GT(outcome.end_x, 60.0);
}

}  // namespace
}  // namespace loopbench::agents
