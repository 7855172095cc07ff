// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <vector>

#include "loopbench/agents/observation.h"
#include "loopbench/agents/plugin_abi.h"
#include "loopbench/agents/trajectory.h"

namespace loopbench::agents {

loopbench_route_point_v1 ToAbi(const RoutePoint& point);

/// Builds the C view of an observation; the storage is reused from step to step.
class AbiObservationBuilder {
 public:
  /// The view is valid until the next Build and while `observation` lives.
  const loopbench_observation_v1& Build(const Observation& observation);

 private:
  loopbench_observation_v1 view_{};
  std::vector<loopbench_route_point_v1> global_plan_;
  const std::vector<RoutePoint>* converted_plan_{nullptr};
  std::vector<loopbench_route_point_v1> dense_route_;
  const DenseRoute* converted_route_{nullptr};
  std::vector<loopbench_image_v1> cameras_;
  std::vector<loopbench_actor_v1> actors_;
  std::vector<loopbench_stop_line_v1> stop_lines_;
};

/// Turns a plugin's action into a control (a trajectory through `controller`).
/// @throws std::runtime_error for an unknown kind or a bad trajectory.
VehicleControl ActionToControl(const loopbench_action_v1& action, PidController& controller,
                               const Observation& observation);

}  // namespace loopbench::agents
