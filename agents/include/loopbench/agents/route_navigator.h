// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <vector>

#include "loopbench/common/route.h"

namespace loopbench::agents {

/// Bench2Drive's downsample_route: keeps the first and last points, every road-option change
/// and lane change, and otherwise a point once more than `distance` m from the last kept one.
std::vector<RoutePoint> DownsampleRoute(const DenseRoute& route, double distance = 50.0);

/// Bench2DriveZoo's RoutePlanner(min_distance, max_distance): pops plan points closer than
/// `min_distance` and gives the next one as target point with its command.
class RouteNavigator {
 public:
  explicit RouteNavigator(std::vector<RoutePoint> plan, double min_distance = 4.0,
                          double max_distance = 50.0);
  /// Advances with the ego position; returns the current target point.
  const RoutePoint& Update(Vec2 ego_position);
  const std::vector<RoutePoint>& plan() const { return plan_; }

 private:
  std::vector<RoutePoint> plan_;
  size_t next_{0};
  double min_distance_;
  double max_distance_;
};

}  // namespace loopbench::agents
