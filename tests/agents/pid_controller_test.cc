// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// Bench2DriveZoo's PIDController (team_code/pid_controller.py) against outputs computed by hand
// from its published gains: steer KP .75 KI .75 KD .3 (window 40), speed KP 5 KI .5 KD 1
// (window 40), throttle clipped to .75, brake when desired < .4 m/s or speed/desired > 1.1.
#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "loopbench/agents/trajectory.h"

namespace loopbench::agents {
namespace {

Trajectory Straight(double step) {
  Trajectory t;
  for (int i = 1; i <= 6; ++i) t.waypoints.push_back({0.0, step * i});
  return t;
}

TEST(PidController, StraightTrajectoryGivesNoSteerAndThrottleFromTheSpeedPid) {
  PidController pid;
  // Waypoints 2 m apart at 0.5 s: desired speed = 5 pairs * 2 m * 2 / 5 = 4 m/s. At 3.9 m/s the
  // speed error is 0.1: throttle = 5 * 0.1 + 0.5 * (0.1 / 40) + 1.0 * (0.1 - 0) = 0.60125.
  VehicleControl c = pid.Control(Straight(2.0), 3.9, {0.0, 20.0});
  EXPECT_DOUBLE_EQ(c.steer, 0.0);
  EXPECT_NEAR(c.throttle, 0.60125, 1e-12);
  EXPECT_EQ(c.brake, 0.0);
  // Second step, same error: the derivative is 0 and the window mean 0.2 / 40:
  // 0.5 + 0.5 * 0.005 = 0.5025.
  c = pid.Control(Straight(2.0), 3.9, {0.0, 20.0});
  EXPECT_NEAR(c.throttle, 0.5025, 1e-12);
}

TEST(PidController, SpeedErrorIsClippedAndThrottleCappedAt075) {
  PidController pid;
  // From standstill the error 4 is clipped to 0.25: 1.25 + 0.5 * 0.00625 + 0.25 > 0.75.
  const VehicleControl c = pid.Control(Straight(2.0), 0.0, {0.0, 20.0});
  EXPECT_DOUBLE_EQ(c.throttle, 0.75);
}

TEST(PidController, AimsAtTheWaypointWhoseMidpointIsNearest4Metres) {
  PidController pid;
  Trajectory t;
  t.waypoints = {{1.0, 3.0}, {2.0, 5.0}, {3.0, 7.0}};
  // Midpoints (1.5, 4) (norm 4.27) and (2.5, 6) (norm 6.5): the aim is waypoint 0, (1, 3).
  // angle = (90 - atan2(3, 1) in degrees) / 90 = 18.4349488 / 90 = 0.2048327647.
  // The target (10, 10) has angle 0.5, not smaller, and differs from the last segment's
  // (0.2951672353) by 0.2048 < 0.3, so the aim stays.
  // steer = angle * (0.75 + 0.75 / 40 + 0.3) = angle * 1.06875 = 0.2189150173.
  const VehicleControl c = pid.Control(t, 0.0, {10.0, 10.0});
  EXPECT_NEAR(c.steer, 0.2189150173, 1e-9);
}

TEST(PidController, UsesTheNearTargetPointWhenTheTrajectoryEndDisagrees) {
  PidController pid;
  // Straight waypoints (angle 0); the target (5, 5) at 45 degrees right: angle_target 0.5,
  // |0.5 - 0| > 0.3 and target y 5 < 10: steer = 0.5 * 1.06875 = 0.534375.
  const VehicleControl c = pid.Control(Straight(2.0), 3.0, {5.0, 5.0});
  EXPECT_NEAR(c.steer, 0.534375, 1e-12);
  // A far target on the same bearing does not take over.
  PidController far;
  EXPECT_DOUBLE_EQ(far.Control(Straight(2.0), 3.0, {20.0, 20.0}).steer, 0.0);
}

TEST(PidController, SteerIntegralIsTheMeanOfA40StepWindow) {
  PidController pid;
  Trajectory t;
  // Aim (1, 3) as above: angle 0.2048327647 every step. After 40 steps the window is full of
  // it: steer = 0.75 a + 0.75 a + 0.3 * 0 = 1.5 a = 0.3072491470.
  t.waypoints = {{1.0, 3.0}, {2.0, 5.0}, {3.0, 7.0}};
  VehicleControl c;
  for (int i = 0; i < 40; ++i) c = pid.Control(t, 0.0, {10.0, 10.0});
  EXPECT_NEAR(c.steer, 0.3072491470, 1e-9);
  // Reset empties the window again.
  pid.Reset();
  EXPECT_NEAR(pid.Control(t, 0.0, {10.0, 10.0}).steer, 0.2189150173, 1e-9);
}

TEST(PidController, BrakesWhenTooFastOrWhenTheTrajectoryStops) {
  PidController pid;
  // 4.5 / 4 = 1.125 > 1.1: brake, no throttle.
  VehicleControl c = pid.Control(Straight(2.0), 4.5, {0.0, 20.0});
  EXPECT_EQ(c.brake, 1.0);
  EXPECT_EQ(c.throttle, 0.0);
  // 4.3 / 4 = 1.075: no brake (and no throttle: the error is clipped at 0).
  c = pid.Control(Straight(2.0), 4.3, {0.0, 20.0});
  EXPECT_EQ(c.brake, 0.0);
  // Waypoints 0.1 m apart: desired 0.2 m/s < 0.4: brake even at standstill.
  c = pid.Control(Straight(0.1), 0.0, {0.0, 20.0});
  EXPECT_EQ(c.brake, 1.0);
  EXPECT_EQ(c.throttle, 0.0);
}

TEST(PidController, UniAdPostProcessCutsThrottleAbove5MetresPerSecond) {
  PidControllerParams params;
  params.post_process = ControlPostProcess::kUniAd;
  PidController pid(params);
  // Waypoints 3 m apart: desired 6 m/s; at 5.5 m/s no brake, throttle > 0 before the cut.
  const VehicleControl c = pid.Control(Straight(3.0), 5.5, {0.0, 20.0});
  EXPECT_EQ(c.throttle, 0.0);
  EXPECT_EQ(c.brake, 0.0);
  PidControllerParams vad_params;
  vad_params.post_process = ControlPostProcess::kVad;
  PidController vad(vad_params);
  EXPECT_GT(vad.Control(Straight(3.0), 5.5, {0.0, 20.0}).throttle, 0.0);
}

TEST(PidController, RefusesTooFewNonFiniteOrWronglySpacedWaypoints) {
  PidController pid;
  Trajectory one;
  one.waypoints = {{0.0, 1.0}};
  EXPECT_THROW(pid.Control(one, 0.0, {0.0, 10.0}), std::invalid_argument);
  Trajectory nan = Straight(1.0);
  nan.waypoints[2].x = std::nan("");
  EXPECT_THROW(pid.Control(nan, 0.0, {0.0, 10.0}), std::invalid_argument);
  Trajectory spaced = Straight(1.0);
  spaced.spacing = 0.1;
  EXPECT_THROW(pid.Control(spaced, 0.0, {0.0, 10.0}), std::invalid_argument);
}

}  // namespace
}  // namespace loopbench::agents
