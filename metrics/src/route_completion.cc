// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// RouteCompletionTest and InRouteTest (Bench2Drive's atomic_criteria.py), and the passed-waypoint
// rule both RC and the min-speed checkpoints use.
#include <algorithm>
#include <limits>

#include "criteria_internal.h"
#include "py_format.h"

namespace loopbench::metrics::internal {

std::vector<double> AccumulatedMeters(const DenseRoute& route) {
  std::vector<double> accum;
  accum.reserve(route.points.size());
  for (std::size_t i = 0; i < route.points.size(); ++i) {
    const double step =
        i == 0 ? 0.0 : Distance(route.points[i - 1].pose.position, route.points[i].pose.position);
    accum.push_back((i == 0 ? 0.0 : accum.back()) + step);
  }
  return accum;
}

PassedWaypointTracker::PassedWaypointTracker(const DenseRoute& route, int window)
    : window_(static_cast<std::size_t>(std::max(window, 0))) {
  positions_.reserve(route.points.size());
  forwards_.reserve(route.points.size());
  for (const RoutePoint& point : route.points) {
    positions_.push_back(point.pose.position);
    forwards_.push_back(point.pose.Forward());
  }
}

void PassedWaypointTracker::Update(Vec2 ego_position) {
  const std::size_t end = std::min(index_ + window_ + 1, positions_.size());
  for (std::size_t index = index_; index < end; ++index) {
    if (Dot(ego_position - positions_[index], forwards_[index]) > 0.0) index_ = index;
  }
}

RouteCompletionCriterion::RouteCompletionCriterion(const DenseRoute& route,
                                                   const CriteriaParams& params)
    : tracker_(route, params.route_completion_window),
      target_(route.points.back().pose.position),
      threshold_(params.route_completion_threshold),
      end_distance_(params.route_end_distance) {
  const std::vector<double> accum = AccumulatedMeters(route);
  accum_percent_.reserve(accum.size());
  for (const double meters : accum) accum_percent_.push_back(meters / accum.back() * 100.0);
}

bool RouteCompletionCriterion::Update(Vec2 ego_position) {
  if (completed_) return false;
  tracker_.Update(ego_position);
  route_completion_ = PyRound(accum_percent_[tracker_.index()], 2);
  if (route_completion_ > threshold_ && Distance(ego_position, target_) < end_distance_) {
    route_completion_ = 100.0;
    completed_ = true;
    return true;
  }
  return false;
}

RouteDeviationCriterion::RouteDeviationCriterion(const DenseRoute& route,
                                                 const CriteriaParams& params)
    : accum_meters_(AccumulatedMeters(route)),
      offroad_max_(params.deviation_distance),
      offroad_min_(params.deviation_distance / 2.0) {
  positions_.reserve(route.points.size());
  for (const RoutePoint& point : route.points) positions_.push_back(point.pose.position);
}

bool RouteDeviationCriterion::Update(Vec2 ego_position) {
  if (failed_) return false;
  double shortest = std::numeric_limits<double>::infinity();
  std::size_t closest = current_index_;
  const std::size_t end = std::min(current_index_ + kWindow + 1, positions_.size());
  for (std::size_t index = current_index_; index < end; ++index) {
    const double distance = Distance(ego_position, positions_[index]);
    if (distance <= shortest) {
      closest = index;
      shortest = distance;
    }
  }
  bool off_route = true;
  if (shortest < offroad_max_) {
    off_route = false;
    in_safe_route_ = shortest < offroad_min_;
  }
  if (closest != current_index_) {
    const double advanced = accum_meters_[closest] - accum_meters_[current_index_];
    if (!in_safe_route_) {
      out_route_distance_ += advanced;
      if (100.0 * out_route_distance_ / accum_meters_.back() > kMaxRoutePercentage) {
        off_route = true;
      }
    }
    current_index_ = closest;
  }
  if (!off_route) return false;
  failed_ = true;
  events_.push_back(
      {"route_dev", "Agent deviated from the route at " + LocationText(ego_position), 1.0});
  return true;
}

}  // namespace loopbench::metrics::internal
