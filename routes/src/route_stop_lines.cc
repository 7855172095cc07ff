// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include <algorithm>

#include "loopbench/routes/route_planner.h"

namespace loopbench::routes {

namespace {

/// The point half way along a polyline.
Vec2 Midpoint(const std::vector<Vec2>& shape) {
  double total = 0.0;
  for (size_t i = 1; i < shape.size(); ++i) total += Distance(shape[i - 1], shape[i]);
  double remaining = total / 2.0;
  for (size_t i = 1; i < shape.size(); ++i) {
    const double segment = Distance(shape[i - 1], shape[i]);
    if (segment >= remaining && segment > 0.0) {
      return shape[i - 1] + (shape[i] - shape[i - 1]) * (remaining / segment);
    }
    remaining -= segment;
  }
  return shape.back();
}

bool RoutePasses(const DenseRoute& route, Vec2 point, double tolerance) {
  return std::any_of(route.points.begin(), route.points.end(), [&](const RoutePoint& p) {
    return Distance(p.pose.position, point) <= tolerance;
  });
}

}  // namespace

std::vector<StopLine> StopLinesOnRoute(const RoadNetwork& network, const DenseRoute& route) {
  constexpr double kTolerance = 1.0;  // m; route points are 1 m apart on the lane centre.
  std::vector<StopLine> kept;
  for (const StopLine& line : network.StopLines()) {
    for (const Connection& connection : network.connections()) {
      if (connection.signal_id != line.signal_id || connection.link_index != line.link_index) {
        continue;
      }
      const auto& lanes = network.lanes();
      const Vec2 probe = connection.via_lane >= 0
                             ? Midpoint(lanes[static_cast<size_t>(connection.via_lane)].shape)
                             : lanes[static_cast<size_t>(connection.to_lane)].shape.front();
      if (RoutePasses(route, probe, kTolerance)) {
        kept.push_back(line);
        break;
      }
    }
  }
  return kept;
}

}  // namespace loopbench::routes
