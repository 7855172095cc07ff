// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// Scenes for the expert's tests: a straight route and an observation that points at lists the
// scene owns.
#pragma once

#include <algorithm>
#include <vector>

#include "loopbench/agents/planner.h"

namespace loopbench::agents::test_scene {

/// A straight route along +x from x = 0 to `length_m`, one point per metre, limit `limit` m/s.
inline DenseRoute StraightRoute(int length_m, double limit = 13.89) {
  DenseRoute route;
  for (int i = 0; i <= length_m; ++i) {
    route.points.push_back(
        {{{static_cast<double>(i), 0.0}, 0.0}, RoadOption::kLaneFollow, false, limit});
  }
  return route;
}

/// m/s^2 the tests' ego gets from `control` at `speed` m/s: the vehicle model's throttle
/// authority (3.5 m/s^2 from rest, fading with speed), its drag and full braking (8 m/s^2).
inline double EgoAcceleration(const VehicleControl& control, double speed) {
  constexpr double kTopAccel = 3.5;
  constexpr double kFullBraking = 8.0;
  double a = control.throttle * kTopAccel * std::max(0.2, 1.0 - speed / 40.0) -
             control.brake * kFullBraking;
  if (speed > 0.0) a -= 0.15 + 0.0025 * speed * speed;
  return a;
}

/// A route, the privileged lists and an observation pointing at them. Not copyable: the
/// observation holds their addresses.
struct ExpertScene {
  DenseRoute route;
  std::vector<ActorView> actors;
  std::vector<StopLine> stop_lines;
  std::vector<SignalState> signals;
  Observation observation;

  ExpertScene() {
    observation.dense_route = &route;
    observation.actors = &actors;
    observation.stop_lines = &stop_lines;
    observation.signals = &signals;
  }
  ExpertScene(const ExpertScene&) = delete;
  ExpertScene& operator=(const ExpertScene&) = delete;
};

}  // namespace loopbench::agents::test_scene
