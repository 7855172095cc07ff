// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include "loopbench/sim/ego_model.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "loopbench/common/time.h"

namespace loopbench::sim {
namespace {

// Arc integration is exact for constant speed and wheel angle; what is left is rounding.
constexpr double kExact = 1e-9;

// A model without resistances and with instant steering, so that speed and wheel angle are
// constant and the closed form applies from the first step.
EgoModelParams IdealParams() {
  EgoModelParams params;
  params.drag_coefficient = 0.0;
  params.rolling_resistance = 0.0;
  params.max_steer_rate = 1e9;
  params.max_speed = 100.0;
  return params;
}

Vec2 RearAxle(const EgoState& state, const EgoModelParams& params) {
  return state.pose.position - state.pose.Forward() * params.rear_axle_to_centre;
}

TEST(EgoModelTest, ConstantSteerFollowsTheClosedFormCircle) {
  const EgoModelParams params = IdealParams();
  const Pose2 start{{10.0, -3.0}, 0.3};
  const double speed = 10.0;
  EgoModel model(params, start, speed);
  const VehicleControl control{.steer = -0.2};  // left
  const double wheel_angle = 0.2 * params.max_steer_angle;
  const double radius = params.wheelbase / std::tan(wheel_angle);
  const double yaw_rate = speed * std::tan(wheel_angle) / params.wheelbase;
  const Vec2 rear0 = RearAxle(model.state(), params);
  const Vec2 centre = rear0 + start.Left() * radius;

  for (int tick = 1; tick <= 400; ++tick) {
    model.Step(control, kTickSeconds);
    const EgoState& state = model.state();
    const double t = tick * kTickSeconds;
    const double heading = start.heading + yaw_rate * t;
    // Rear axle on the circle, at the angle the yaw rate gives.
    const Vec2 expected_rear = centre + Vec2{std::sin(heading), -std::cos(heading)} * radius;
    const Vec2 rear = RearAxle(state, params);
    ASSERT_NEAR(rear.x, expected_rear.x, kExact) << "tick " << tick;
    ASSERT_NEAR(rear.y, expected_rear.y, kExact) << "tick " << tick;
    ASSERT_NEAR(Distance(rear, centre), radius, kExact);
    ASSERT_NEAR(WrapAngle(state.pose.heading - heading), 0.0, kExact);
    ASSERT_NEAR(state.yaw_rate, yaw_rate, kExact);
    ASSERT_NEAR(state.steer_angle, wheel_angle, kExact);
    ASSERT_NEAR(state.forward_speed(), speed, kExact);
  }
}

TEST(EgoModelTest, AccelerationIncludesCentripetal) {
  const EgoModelParams params = IdealParams();
  EgoModel model(params, Pose2{}, 8.0);
  const VehicleControl control{.steer = 0.3};
  for (int i = 0; i < 20; ++i) model.Step(control, kTickSeconds);
  const EgoState& state = model.state();
  // The box centre turns about the circle centre at the yaw rate: |a| = w * |v| (a finite
  // difference over one step sees 2 sin(w dt / 2) / dt instead of w).
  const double w = std::abs(state.yaw_rate);
  const double expected = 2.0 * std::sin(0.5 * w * kTickSeconds) / kTickSeconds * state.speed();
  EXPECT_NEAR(Norm(state.acceleration), expected, 1e-9);
  // It points to the right of the heading (a right turn).
  EXPECT_LT(Dot(state.acceleration, state.pose.Left()), 0.0);
}

TEST(EgoModelTest, PositiveSteerTurnsRight) {
  EgoModel model(EgoModelParams{}, Pose2{}, 5.0);
  for (int i = 0; i < 20; ++i)
    model.Step(VehicleControl{.steer = 0.5, .throttle = 0.3}, kTickSeconds);
  const EgoState& state = model.state();
  EXPECT_LT(state.steer_angle, 0.0);
  EXPECT_LT(state.yaw_rate, 0.0);
  EXPECT_LT(state.pose.heading, 0.0);
  EXPECT_LT(state.pose.position.y, 0.0);
  EXPECT_GT(state.pose.position.x, 0.0);
}

TEST(EgoModelTest, StraightBrakingDistanceIsVSquaredOverTwoA) {
  EgoModelParams params = IdealParams();
  const double speed = 20.0;
  EgoModel model(params, Pose2{}, speed);
  for (int i = 0; i < 200; ++i) model.Step(VehicleControl{.brake = 1.0}, kTickSeconds);
  const double expected = speed * speed / (2.0 * params.max_braking);
  // The stop inside a sub-step is integrated exactly too.
  EXPECT_NEAR(model.state().pose.position.x, expected, 1e-9);
  EXPECT_EQ(model.state().forward_speed(), 0.0);
  EXPECT_EQ(model.state().pose.position.y, 0.0);
}

TEST(EgoModelTest, BrakingAndDragNeverReverse) {
  EgoModel model(EgoModelParams{}, Pose2{}, 10.0);
  double last_x = model.state().pose.position.x;
  for (int i = 0; i < 100; ++i) {
    model.Step(VehicleControl{.brake = 0.3}, kTickSeconds);
    ASSERT_GE(model.state().forward_speed(), 0.0);
    ASSERT_GE(model.state().pose.position.x, last_x);
    last_x = model.state().pose.position.x;
  }
  EXPECT_EQ(model.state().forward_speed(), 0.0);
  // Coasting to rest on drag and rolling resistance alone, then staying there.
  EgoModel coasting(EgoModelParams{}, Pose2{}, 3.0);
  for (int i = 0; i < 1000; ++i) coasting.Step(VehicleControl{}, kTickSeconds);
  EXPECT_EQ(coasting.state().forward_speed(), 0.0);
  // The hand brake alone stops the car too.
  EgoModel hand(EgoModelParams{}, Pose2{}, 12.0);
  for (int i = 0; i < 60; ++i) hand.Step(VehicleControl{.hand_brake = true}, kTickSeconds);
  EXPECT_EQ(hand.state().forward_speed(), 0.0);
}

TEST(EgoModelTest, SteeringIsRateLimited) {
  const EgoModelParams params;
  EgoModel model(params, Pose2{}, 5.0);
  model.Step(VehicleControl{.steer = -1.0}, kTickSeconds);
  EXPECT_NEAR(model.state().steer_angle, params.max_steer_rate * kTickSeconds, kExact);
  for (int i = 0; i < 40; ++i) model.Step(VehicleControl{.steer = -1.0}, kTickSeconds);
  EXPECT_NEAR(model.state().steer_angle, params.max_steer_angle, kExact);
  // Back the other way at the same rate.
  model.Step(VehicleControl{.steer = 1.0}, kTickSeconds);
  EXPECT_NEAR(model.state().steer_angle,
              params.max_steer_angle - params.max_steer_rate * kTickSeconds, kExact);
}

TEST(EgoModelTest, ThrottleRespectsSpeedLimitsBothWays) {
  const EgoModelParams params;
  EgoModel model(params, Pose2{}, 0.0);
  model.Step(VehicleControl{.throttle = 1.0}, kTickSeconds);
  // From rest: full throttle less rolling resistance.
  EXPECT_NEAR(model.state().forward_speed(),
              (params.max_acceleration - params.rolling_resistance) * kTickSeconds, 1e-3);
  double last = 0.0;
  for (int i = 0; i < 4000; ++i) {
    model.Step(VehicleControl{.throttle = 1.0}, kTickSeconds);
    ASSERT_GE(model.state().forward_speed(), last);
    ASSERT_LT(model.state().forward_speed(), params.max_speed);
    last = model.state().forward_speed();
  }
  EXPECT_GT(last, 20.0);

  EgoModel reversing(params, Pose2{}, 0.0);
  for (int i = 0; i < 400; ++i) {
    reversing.Step(VehicleControl{.throttle = 1.0, .reverse = true}, kTickSeconds);
    ASSERT_LE(reversing.state().forward_speed(), 0.0);
    ASSERT_GE(reversing.state().forward_speed(), -params.max_reverse_speed);
  }
  EXPECT_LT(reversing.state().pose.position.x, -10.0);
  EXPECT_NEAR(reversing.state().forward_speed(), -params.max_reverse_speed, 0.5);
}

}  // namespace
}  // namespace loopbench::sim
