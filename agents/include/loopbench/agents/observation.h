// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <vector>

#include "loopbench/common/route.h"
#include "loopbench/common/time.h"
#include "loopbench/common/world_view.h"

namespace loopbench::agents {

/// What a planner sees on one tick. Pointers are non-owning and valid for the call only.
struct Observation {
  Tick tick{0};
  double time{0.0};  ///< s of simulated time.
  EgoState ego;

  /// Bench2Drive's RoutePlanner(4 m, 50 m) output: the next target point (world frame) and
  /// its navigation command.
  Vec2 target_point;
  RoadOption command{RoadOption::kLaneFollow};
  /// The global plan downsampled as Bench2Drive does (50 m, plus every road-option change).
  const std::vector<RoutePoint>* global_plan{nullptr};

  // Privileged information: filled only for planners that declare privileged() (the results
  // record that they did, as leaderboards mark privileged methods).
  const DenseRoute* dense_route{nullptr};
  const std::vector<ActorView>* actors{nullptr};
  const std::vector<StopLine>* stop_lines{nullptr};
  const std::vector<SignalState>* signals{nullptr};  ///< One per stop line.
};

}  // namespace loopbench::agents
