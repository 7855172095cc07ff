// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include "loopbench/agents/planner.h"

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

}  // namespace loopbench::agents
