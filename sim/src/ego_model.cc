// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include "loopbench/sim/ego_model.h"

#include <algorithm>
#include <cmath>

namespace loopbench::sim {
namespace {

// Sub-steps per Step: the steering rate limit and the speed-dependent forces (drag, throttle
// fade) are piecewise constant over a sub-step; within one, motion is integrated exactly.
constexpr int kSubsteps = 5;

// Below this yaw change per sub-step the arc's chord factor uses its Taylor series.
constexpr double kSmallAngle = 1e-4;

double Sign(double x) { return (x > 0.0) - (x < 0.0); }

// sin(x) / x, accurate near zero.
double Sinc(double x) {
  if (std::abs(x) < kSmallAngle) return 1.0 - x * x / 6.0;
  return std::sin(x) / x;
}

}  // namespace

EgoModel::EgoModel(const EgoModelParams& params, const Pose2& start, double start_speed)
    : params_(params), speed_(start_speed) {
  state_.pose = start;
  state_.velocity = start.Forward() * start_speed;
  state_.length = params.length;
  state_.width = params.width;
}

void EgoModel::Step(const VehicleControl& control, double dt) {
  const double h = dt / kSubsteps;
  const double wheelbase = params_.wheelbase;
  const Vec2 velocity_before = state_.velocity;

  // The model integrates the rear axle; the state reports the box centre.
  Vec2 rear = state_.pose.position - state_.pose.Forward() * params_.rear_axle_to_centre;
  double heading = state_.pose.heading;
  double wheel_angle = state_.steer_angle;
  double speed = speed_;

  // CARLA: steer > 0 turns right, i.e. clockwise, i.e. a negative wheel angle in our frame.
  const double target_wheel_angle = std::clamp(-control.steer, -1.0, 1.0) * params_.max_steer_angle;
  const double max_wheel_change = params_.max_steer_rate * h;

  for (int i = 0; i < kSubsteps; ++i) {
    wheel_angle +=
        std::clamp(target_wheel_angle - wheel_angle, -max_wheel_change, max_wheel_change);

    // Drive force: forward gear fades out towards max_speed, reverse towards max_reverse_speed.
    double drive = 0.0;
    if (control.reverse) {
      const double fade = 1.0 - std::max(0.0, -speed) / params_.max_reverse_speed;
      drive = -control.throttle * params_.max_acceleration * std::max(0.0, fade);
    } else {
      const double fade = 1.0 - std::max(0.0, speed) / params_.max_speed;
      drive = control.throttle * params_.max_acceleration * std::max(0.0, fade);
    }
    // Resistances oppose motion and can bring the car to rest, never reverse it.
    double resist = control.brake * params_.max_braking +
                    (control.hand_brake ? params_.hand_brake_deceleration : 0.0) +
                    params_.drag_coefficient * speed * speed;

    // Integrate speed with constant acceleration over the sub-step, stopping exactly at zero.
    double distance = 0.0;
    double remaining = h;
    if (speed != 0.0) {
      const double accel = drive - Sign(speed) * (resist + params_.rolling_resistance);
      const double next = speed + accel * h;
      if (Sign(next) == Sign(speed)) {
        distance = (speed + next) * 0.5 * h;
        speed = next;
        remaining = 0.0;
      } else {
        const double t_stop = -speed / accel;
        distance = speed * 0.5 * t_stop;
        speed = 0.0;
        remaining = h - t_stop;
        resist = control.brake * params_.max_braking +
                 (control.hand_brake ? params_.hand_brake_deceleration : 0.0);
      }
    }
    if (speed == 0.0 && remaining > 0.0) {
      // From rest the drive must overcome the resistances (rolling counts once moving).
      const double net = std::abs(drive) - resist - params_.rolling_resistance;
      if (net > 0.0) {
        const double accel = Sign(drive) * net;
        distance += 0.5 * accel * remaining * remaining;
        speed = accel * remaining;
      }
    }
    speed = std::clamp(speed, -params_.max_reverse_speed, params_.max_speed);

    // Exact arc of the rear axle: constant wheel angle over the sub-step gives a circle of
    // radius L / tan(delta); the displacement is the chord, along the mean heading.
    const double yaw_change = distance * std::tan(wheel_angle) / wheelbase;
    const double chord = distance * Sinc(0.5 * yaw_change);
    rear = rear + UnitVector(heading + 0.5 * yaw_change) * chord;
    heading += yaw_change;
  }

  heading = WrapAngle(heading);
  speed_ = speed;
  state_.steer_angle = wheel_angle;
  state_.yaw_rate = speed * std::tan(wheel_angle) / wheelbase;
  state_.pose.heading = heading;
  state_.pose.position = rear + UnitVector(heading) * params_.rear_axle_to_centre;
  // Rigid-body velocity of the box centre: the rear axle's plus the yaw about it.
  state_.velocity = state_.pose.Forward() * speed +
                    state_.pose.Left() * (state_.yaw_rate * params_.rear_axle_to_centre);
  // Finite difference over the step, so consumers see centripetal acceleration too.
  state_.acceleration = (state_.velocity - velocity_before) * (1.0 / dt);
}

}  // namespace loopbench::sim
