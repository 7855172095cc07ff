// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include "baseline_planners.h"

#include <algorithm>

namespace loopbench::agents {

void LaneFollowPlanner::Reset(std::uint64_t /*seed*/) { follower_ = RouteFollower{}; }

VehicleControl LaneFollowPlanner::Step(const Observation& observation) {
  const DenseRoute& route = *observation.dense_route;
  follower_.UpdateIndex(route, observation.ego);
  const double speed = observation.ego.forward_speed();
  const double error = follower_.CurveSpeed(route) - speed;
  VehicleControl control = AccelerationToControl(std::clamp(1.0 * error, -3.0, 2.0), speed);
  control.steer = follower_.PurePursuitSteer(route, observation.ego);
  return control;
}

Trajectory ConstantVelocityPlanner::PlanTrajectory(const Observation& /*observation*/) {
  Trajectory trajectory;
  for (int i = 1; i <= 6; ++i) trajectory.waypoints.push_back({0.0, speed_ * 0.5 * i});
  return trajectory;
}

}  // namespace loopbench::agents
