// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include "loopbench/agents/route_navigator.h"

#include <algorithm>

#include "loopbench/common/error.h"

namespace loopbench::agents {

namespace {
bool IsLaneChange(RoadOption option) {
  return option == RoadOption::kChangeLaneLeft || option == RoadOption::kChangeLaneRight;
}
}  // namespace

std::vector<RoutePoint> DownsampleRoute(const DenseRoute& route, double distance) {
  std::vector<RoutePoint> kept;
  const auto& points = route.points;
  if (points.empty()) return kept;
  double travelled = 0.0;
  for (size_t i = 0; i < points.size(); ++i) {
    if (i == 0 || i + 1 == points.size()) {
      kept.push_back(points[i]);
      travelled = 0.0;
      continue;
    }
    travelled += Distance(points[i - 1].pose.position, points[i].pose.position);
    const bool option_changed = points[i].option != points[i - 1].option;
    if (IsLaneChange(points[i].option) || option_changed || travelled > distance) {
      kept.push_back(points[i]);
      travelled = 0.0;
    }
  }
  return kept;
}

RouteNavigator::RouteNavigator(std::vector<RoutePoint> plan, double min_distance,
                               double max_distance)
    : plan_(std::move(plan)), min_distance_(min_distance), max_distance_(max_distance) {
  LOOPBENCH_DEMAND(!plan_.empty());
}

const RoutePoint& RouteNavigator::Update(Vec2 ego_position) {
  // As Bench2DriveZoo's RoutePlanner.run_step: among the points within max_distance of route
  // length ahead, find the last one closer than min_distance (the farthest such), pop up to it
  // (keeping two points), and give the point after the current one.
  size_t to_pop = 0;
  double farthest_in_range = -1.0;
  double cumulative_distance = 0.0;
  for (size_t i = next_ + 1; i < plan_.size(); ++i) {
    if (cumulative_distance > max_distance_) break;
    cumulative_distance += Distance(plan_[i].pose.position, plan_[i - 1].pose.position);
    const double distance = Distance(plan_[i].pose.position, ego_position);
    if (distance <= min_distance_ && distance > farthest_in_range) {
      farthest_in_range = distance;
      to_pop = i - next_;
    }
  }
  for (size_t popped = 0; popped < to_pop && plan_.size() - next_ > 2; ++popped) ++next_;
  return plan_[std::min(next_ + 1, plan_.size() - 1)];
}

}  // namespace loopbench::agents
