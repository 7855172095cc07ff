// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include "loopbench/common/pose2.h"

namespace loopbench {

/// CARLA's RoadOption, with CARLA's integer values (Bench2Drive's navigation command).
enum class RoadOption : std::int8_t {
  kVoid = -1,
  kLeft = 1,
  kRight = 2,
  kStraight = 3,
  kLaneFollow = 4,
  kChangeLaneLeft = 5,
  kChangeLaneRight = 6,
};

std::string_view ToString(RoadOption option);

/// One point of a route densified to about 1 m, as CARLA's GlobalRoutePlanner traces it.
struct RoutePoint {
  Pose2 pose;  ///< On the lane centre line, heading along the lane.
  RoadOption option{RoadOption::kLaneFollow};
  bool in_junction{false};
  double speed_limit{13.89};  ///< m/s, of the lane the point is on.
};

/// A planned route: the dense points in driving order. Immutable once planned.
struct DenseRoute {
  std::vector<RoutePoint> points;

  /// Total arc length in metres.
  double Length() const;
};

}  // namespace loopbench
