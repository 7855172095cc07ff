// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include "loopbench/agents/planner.h"
#include "loopbench/agents/trajectory.h"

#include "route_following.h"

namespace loopbench::agents {

/// Follows the route at the curve-limited speed limit and reacts to nothing: the blind
/// baseline that every scenario putting something in its way should defeat.
class LaneFollowPlanner final : public Planner {
 public:
  void Reset(std::uint64_t seed) override;
  VehicleControl Step(const Observation& observation) override;
  bool privileged() const override { return true; }  // reads the dense route

 private:
  RouteFollower follower_;
};

/// Holds the brake: a trivial reference (route completion 0, never collides by its own motion).
class StopPlanner final : public Planner {
 public:
  void Reset(std::uint64_t /*seed*/) override {}
  VehicleControl Step(const Observation& /*observation*/) override {
    VehicleControl control;
    control.brake = 1.0;
    return control;
  }
  bool privileged() const override { return false; }
};

/// Plans a constant-speed trajectory straight along its heading and hands it to Bench2Drive's
/// PID controller, which aims at the route's target point when that needs less steering or
/// the target is near and off the trajectory's end. Reads no privileged information: a
/// reference for what the target-point rule of the PID alone achieves.
class ConstantVelocityPlanner final : public TrajectoryPlanner {
 public:
  explicit ConstantVelocityPlanner(double speed = 5.0) : speed_(speed) {}
  bool privileged() const override { return false; }

 private:
  void DoReset(std::uint64_t /*seed*/) override {}
  Trajectory PlanTrajectory(const Observation& observation) override;
  double speed_;  ///< m/s.
};

}  // namespace loopbench::agents
