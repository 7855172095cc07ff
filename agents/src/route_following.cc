// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include "route_following.h"

#include <algorithm>
#include <cmath>

namespace loopbench::agents {

size_t RouteFollower::UpdateIndex(const DenseRoute& route, const EgoState& ego) {
  const auto& points = route.points;
  // Route points are about 1 m apart: a 20 m window covers any speed at 20 Hz.
  const size_t end = std::min(points.size(), index_ + 20);
  double best = Distance(points[index_].pose.position, ego.pose.position);
  for (size_t i = index_ + 1; i < end; ++i) {
    const double d = Distance(points[i].pose.position, ego.pose.position);
    if (d < best) {
      best = d;
      index_ = i;
    }
  }
  return index_;
}

double LateralProfile::At(size_t index) const {
  if (offset == 0.0 || index < ramp_in_start || index > ramp_out_end) return 0.0;
  if (index < full_start) {
    return offset * static_cast<double>(index - ramp_in_start) /
           static_cast<double>(std::max<size_t>(full_start - ramp_in_start, 1));
  }
  if (index > full_end) {
    return offset * static_cast<double>(ramp_out_end - index) /
           static_cast<double>(std::max<size_t>(ramp_out_end - full_end, 1));
  }
  return offset;
}

Vec2 LateralProfile::Shifted(const DenseRoute& route, size_t index) const {
  const Pose2& pose = route.points[index].pose;
  return pose.position + pose.Left() * At(index);
}

double RouteFollower::PurePursuitSteer(const DenseRoute& route, const EgoState& ego) const {
  return PurePursuitSteer(route, ego, LateralProfile{});
}

double RouteFollower::PurePursuitSteer(const DenseRoute& route, const EgoState& ego,
                                       const LateralProfile& profile) const {
  const auto& points = route.points;
  const double speed = ego.speed();
  const double lookahead = std::clamp(3.0 + 0.6 * speed, 4.0, 15.0);
  // The rear axle is the pure-pursuit reference point of a bicycle model.
  const Vec2 rear_axle = ego.pose.ToWorld({-kWheelbase / 2.0, 0.0});
  size_t target = index_;
  while (target + 1 < points.size() &&
         Distance(profile.Shifted(route, target), rear_axle) < lookahead) {
    ++target;
  }
  const Vec2 local = Pose2{rear_axle, ego.pose.heading}.ToLocal(profile.Shifted(route, target));
  const double distance_squared = std::max(Dot(local, local), 1e-6);
  const double curvature = 2.0 * local.y / distance_squared;  // positive: turn left
  const double wheel_angle = std::atan(kWheelbase * curvature);
  return std::clamp(-wheel_angle / kMaxSteerAngle, -1.0, 1.0);
}

double RouteFollower::CurveSpeed(const DenseRoute& route, double horizon,
                                 double max_lateral_acceleration) const {
  const auto& points = route.points;
  double speed = points[index_].speed_limit;
  double travelled = 0.0;
  for (size_t i = index_ + 1; i + 2 < points.size() && travelled < horizon; ++i) {
    travelled += Distance(points[i - 1].pose.position, points[i].pose.position);
    speed = std::min(speed, points[i].speed_limit);
    // Curvature over a 2-point span: heading change per metre.
    const double span = Distance(points[i].pose.position, points[i + 2].pose.position);
    if (span < 1e-3) continue;
    const double curvature =
        std::abs(WrapAngle(points[i + 2].pose.heading - points[i].pose.heading)) / span;
    if (curvature > 1e-4) speed = std::min(speed, std::sqrt(max_lateral_acceleration / curvature));
  }
  return speed;
}

VehicleControl AccelerationToControl(double acceleration, double speed) {
  VehicleControl control;
  if (acceleration >= 0.0) {
    // The model's throttle authority fades with speed; compensate roughly for drag.
    const double authority = kMaxAcceleration * std::max(0.2, 1.0 - speed / 40.0);
    control.throttle =
        std::clamp((acceleration + 0.15 + 0.0025 * speed * speed) / authority, 0.0, 1.0);
  } else {
    control.brake = std::clamp(-acceleration / kMaxBraking, 0.0, 1.0);
  }
  return control;
}

}  // namespace loopbench::agents
