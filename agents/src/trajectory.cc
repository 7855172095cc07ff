// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include "loopbench/agents/trajectory.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <stdexcept>
#include <string>

#include "loopbench/common/error.h"

namespace loopbench::agents {

Pid::Pid(double kp, double ki, double kd, int window)
    : kp_(kp), ki_(ki), kd_(kd), size_(static_cast<size_t>(window)) {
  LOOPBENCH_DEMAND(window >= 2);
  Reset();
}

void Pid::Reset() { window_.assign(size_, 0.0); }

double Pid::Step(double error) {
  window_.push_back(error);
  window_.pop_front();
  const double integral =
      std::accumulate(window_.begin(), window_.end(), 0.0) / static_cast<double>(size_);
  const double derivative = window_[size_ - 1] - window_[size_ - 2];
  return kp_ * error + ki_ * integral + kd_ * derivative;
}

PidController::PidController(const PidControllerParams& params)
    : params_(params),
      turn_(params.turn_kp, params.turn_ki, params.turn_kd, params.turn_window),
      speed_(params.speed_kp, params.speed_ki, params.speed_kd, params.speed_window) {}

void PidController::Reset() {
  turn_.Reset();
  speed_.Reset();
}

namespace {
// Bench2DriveZoo: degrees(pi/2 - atan2(y, x)) / 90, with x right and y forward: 0 straight
// ahead, positive to the right.
double SteerAngle(Vec2 v) {
  return (std::numbers::pi / 2.0 - std::atan2(v.y, v.x)) * 180.0 / std::numbers::pi / 90.0;
}
}  // namespace

VehicleControl PidController::Control(const Trajectory& trajectory, double speed, Vec2 target) {
  const auto& wp = trajectory.waypoints;
  if (wp.size() < 2) {
    throw std::invalid_argument("trajectory has " + std::to_string(wp.size()) +
                                " waypoints; the PID controller needs at least 2");
  }
  if (std::abs(trajectory.spacing - 0.5) > 1e-9) {
    throw std::invalid_argument("trajectory spacing " + std::to_string(trajectory.spacing) +
                                " s; Bench2Drive's PID controller is tuned for 0.5 s");
  }
  for (const Vec2& p : wp) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
      throw std::invalid_argument("trajectory has a non-finite waypoint");
    }
  }
  if (!std::isfinite(speed) || !std::isfinite(target.x) || !std::isfinite(target.y)) {
    throw std::invalid_argument("PID controller input speed or target is non-finite");
  }

  const size_t num_pairs = wp.size() - 1;
  double best_norm = 1e5;
  double desired_speed = 0.0;
  Vec2 aim = wp[0];
  for (size_t i = 0; i < num_pairs; ++i) {
    desired_speed += Distance(wp[i + 1], wp[i]) * 2.0 / static_cast<double>(num_pairs);
    const double norm = Norm((wp[i + 1] + wp[i]) * 0.5);
    if (std::abs(params_.aim_distance - best_norm) > std::abs(params_.aim_distance - norm)) {
      aim = wp[i];
      best_norm = norm;
    }
  }
  const Vec2 aim_last = wp[wp.size() - 1] - wp[wp.size() - 2];
  const double angle = SteerAngle(aim);
  const double angle_last = SteerAngle(aim_last);
  const double angle_target = SteerAngle(target);
  // Aim at the target point when it needs less steering, or when the trajectory's end
  // disagrees with it while it is near (sudden turn commands).
  const bool use_target = std::abs(angle_target) < std::abs(angle) ||
                          (std::abs(angle_target - angle_last) > params_.angle_threshold &&
                           target.y < params_.distance_threshold);
  const double angle_final = use_target ? angle_target : angle;

  VehicleControl control;
  control.steer = std::clamp(turn_.Step(angle_final), -1.0, 1.0);
  const bool brake =
      desired_speed < params_.brake_speed || (speed / desired_speed) > params_.brake_ratio;
  const double delta = std::clamp(desired_speed - speed, 0.0, params_.clip_delta);
  double throttle = std::clamp(speed_.Step(delta), 0.0, params_.max_throttle);
  if (brake) throttle = 0.0;
  control.throttle = throttle;
  control.brake = brake ? 1.0 : 0.0;

  if (params_.post_process != ControlPostProcess::kNone) {
    if (control.brake < 0.05) control.brake = 0.0;
    if (control.throttle > control.brake) control.brake = 0.0;
    if (params_.post_process == ControlPostProcess::kUniAd && speed > 5.0) control.throttle = 0.0;
    control.throttle = std::min(control.throttle, 0.75);
  }
  return control;
}

void TrajectoryPlanner::Reset(std::uint64_t seed) {
  controller_.Reset();
  DoReset(seed);
}

VehicleControl TrajectoryPlanner::Step(const Observation& observation) {
  return controller_.Control(PlanTrajectory(observation), observation.ego.forward_speed(),
                             TargetPointInEgoFrame(observation));
}

}  // namespace loopbench::agents
