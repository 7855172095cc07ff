// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "loopbench/agents/observation.h"
#include "loopbench/common/control.h"

namespace loopbench::agents {

/// A planner: observation in, CARLA-style control out, once per 20 Hz tick.
/// A planner may throw from Step; the runner ends that route as "Failed - Agent crashed".
class Planner {
 public:
  virtual ~Planner() = default;
  /// Called before the first Step of every route with the route's agent seed.
  virtual void Reset(std::uint64_t seed) = 0;
  virtual VehicleControl Step(const Observation& observation) = 0;
  /// True when the planner reads privileged information (object list, lights, dense route).
  virtual bool privileged() const = 0;
};

/// Names of the built-in planners, sorted.
std::vector<std::string> BuiltInPlannerNames();

/// A built-in planner by name.
/// @throws InputError listing the known names when `name` is unknown.
std::unique_ptr<Planner> MakePlanner(std::string_view name);

}  // namespace loopbench::agents
