// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "loopbench/common/route.h"

/// Route geometry the expert's parts share (expert_planner.cc, expert_bypass.cc,
/// expert_junction.cc).
namespace loopbench::agents::expert {

/// The first route index whose arc length reaches `s` (clamped to the route).
inline size_t IndexAt(const std::vector<double>& arc, double s) {
  const auto it = std::lower_bound(arc.begin(), arc.end(), s);
  if (it == arc.end()) return arc.size() - 1;
  return static_cast<size_t>(it - arc.begin());
}

/// The route point nearest to `position` in [first, last), and the position in its frame.
struct RouteProjection {
  size_t index{0};
  Vec2 local;
  bool found{false};
};

inline RouteProjection Project(const DenseRoute& route, size_t first, size_t last, Vec2 position) {
  RouteProjection best;
  double best_distance = 1e18;
  for (size_t i = first; i < last && i < route.points.size(); ++i) {
    const double d = Distance(route.points[i].pose.position, position);
    if (d < best_distance) {
      best_distance = d;
      best.index = i;
    }
  }
  if (best_distance > 1e17) return best;
  best.local = route.points[best.index].pose.ToLocal(position);
  // Beyond the scanned range's ends the nearest point is an end point: still a match if the
  // actor lies along the route from it.
  best.found = std::abs(best.local.x) < 3.0 || best.index + 1 == last || best.index == first;
  return best;
}

/// s to cover `distance` m from `speed` m/s accelerating at `acceleration` m/s^2 up to
/// `top_speed` m/s.
inline double TravelTime(double distance, double speed, double acceleration, double top_speed) {
  if (distance <= 0.0) return 0.0;
  const double v0 = std::max(speed, 0.0);
  const double v_max = std::max({top_speed, v0, 0.5});
  const double t_accelerate = (v_max - v0) / acceleration;
  const double d_accelerate = v0 * t_accelerate + 0.5 * acceleration * t_accelerate * t_accelerate;
  if (distance <= d_accelerate) {
    return (-v0 + std::sqrt(v0 * v0 + 2.0 * acceleration * distance)) / acceleration;
  }
  return t_accelerate + (distance - d_accelerate) / v_max;
}

}  // namespace loopbench::agents::expert
