// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <deque>
#include <vector>

#include "loopbench/agents/planner.h"
#include "loopbench/common/control.h"
#include "loopbench/common/vec2.h"

namespace loopbench::agents {

/// A planned trajectory as the Bench2DriveZoo baselines predict it: waypoints in the ego frame
/// with x to the right and y forward (metres), the first one `spacing` s ahead of now, one
/// every `spacing` s (UniAD and VAD predict 6, TCP 4).
struct Trajectory {
  std::vector<Vec2> waypoints;
  double spacing{0.5};  ///< s between consecutive waypoints.
};

/// Bench2DriveZoo's PID (team_code/pid_controller.py): the window starts full of zeros, the
/// integral is the window's mean and the derivative the last difference.
class Pid {
 public:
  Pid(double kp, double ki, double kd, int window);
  double Step(double error);
  void Reset();

 private:
  double kp_, ki_, kd_;
  std::deque<double> window_;
  size_t size_;
};

/// What a Bench2Drive agent does to the PID's output before sending it (its run_step).
enum class ControlPostProcess : std::uint8_t {
  kNone,   ///< The PID controller's output as it is.
  kUniAd,  ///< brake < 0.05 -> 0; throttle > brake -> brake 0; speed > 5 m/s -> throttle 0.
  kVad,    ///< As kUniAd without the 5 m/s throttle cut.
};

/// The published gains and thresholds of Bench2DriveZoo's PIDController.
struct PidControllerParams {
  double turn_kp{0.75}, turn_ki{0.75}, turn_kd{0.3};
  int turn_window{40};
  double speed_kp{5.0}, speed_ki{0.5}, speed_kd{1.0};
  int speed_window{40};
  double max_throttle{0.75};
  double brake_speed{0.4};   ///< m/s: brake when the desired speed is below it.
  double brake_ratio{1.1};   ///< brake when speed / desired speed exceeds it.
  double clip_delta{0.25};   ///< m/s: the speed error is clipped to [0, clip_delta].
  double aim_distance{4.0};  ///< m.
  double angle_threshold{0.3};
  double distance_threshold{10.0};  ///< m.
  ControlPostProcess post_process{ControlPostProcess::kNone};
};

/// Bench2DriveZoo's trajectory-to-control controller (the uniad/vad branch; TCP's is the same
/// with its own post-processing). Stateful: one per route, Reset between routes.
class PidController {
 public:
  explicit PidController(const PidControllerParams& params = {});
  void Reset();
  /// `waypoints`: at least 2, ego frame x right, y forward; the spacing must be 0.5 s (the
  /// gains and the speed estimate assume it). `speed`: speedometer, m/s. `target`: the route
  /// target point in the same frame.
  /// @throws std::invalid_argument for fewer than 2 waypoints, a non-finite value or another
  /// spacing.
  VehicleControl Control(const Trajectory& trajectory, double speed, Vec2 target);

 private:
  PidControllerParams params_;
  Pid turn_;
  Pid speed_;
};

/// A planner that outputs trajectories: Step turns PlanTrajectory's output into a control with
/// Bench2DriveZoo's PID controller, so the runner still receives a VehicleControl.
class TrajectoryPlanner : public Planner {
 public:
  explicit TrajectoryPlanner(const PidControllerParams& params = {}) : controller_(params) {}
  void Reset(std::uint64_t seed) final;
  VehicleControl Step(const Observation& observation) final;

 private:
  virtual void DoReset(std::uint64_t seed) = 0;
  virtual Trajectory PlanTrajectory(const Observation& observation) = 0;
  PidController controller_;
};

}  // namespace loopbench::agents
