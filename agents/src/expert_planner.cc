// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include "expert_planner.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace loopbench::agents {

namespace {

/// The first route index whose arc length reaches `s` (clamped to the route).
size_t IndexAt(const std::vector<double>& arc, double s) {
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

RouteProjection Project(const DenseRoute& route, size_t first, size_t last, Vec2 position) {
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

}  // namespace

void ExpertPlanner::Reset(std::uint64_t /*seed*/) {
  follower_ = RouteFollower{};
  bypass_ = LateralProfile{};
  arc_.clear();
  arc_route_ = nullptr;
  waiting_for_gap_ = false;
  wait_index_ = 0;
  held_since_ = 0.0;
}

VehicleControl ExpertPlanner::Step(const Observation& observation) {
  const DenseRoute& route = *observation.dense_route;
  const EgoState& ego = observation.ego;
  follower_.UpdateIndex(route, ego);
  if (arc_route_ != &route || arc_.size() != route.points.size()) {
    arc_route_ = &route;
    arc_.assign(route.points.size(), 0.0);
    for (size_t i = 1; i < route.points.size(); ++i) {
      arc_[i] =
          arc_[i - 1] + Distance(route.points[i - 1].pose.position, route.points[i].pose.position);
    }
  }
  if (bypass_.offset != 0.0 && follower_.index() >= bypass_.ramp_out_end)
    bypass_ = LateralProfile{};
  waiting_for_gap_ = false;
  if (ego.forward_speed() >= 1.0) held_since_ = observation.time;
  // Only once held up: where the route itself leads past an obstacle, no swerve is needed.
  if (params_.bypass_obstacles && params_.react_to_actors && bypass_.offset == 0.0 &&
      observation.time - held_since_ >= params_.bypass_hold_time && observation.actors != nullptr &&
      !route.points.empty()) {
    PlanBypass(observation);
  }
  const double speed = ego.forward_speed();
  double desired_speed = follower_.CurveSpeed(route);
  if (bypass_.offset != 0.0) {
    // Pulling out from close behind the obstacle: slowly, so the car turns within the ramp.
    const bool pulling_out = follower_.index() < bypass_.full_start;
    desired_speed = std::min(desired_speed, pulling_out ? 3.0 : params_.bypass_speed);
  }
  const double acceleration = IdmAcceleration(speed, desired_speed, FindLeader(observation));
  VehicleControl control = AccelerationToControl(acceleration, speed);
  // Hold still firmly once stopped behind something, instead of creeping.
  if (speed < 0.3 && acceleration < 0.0) control.brake = 1.0;
  control.steer = follower_.PurePursuitSteer(route, ego, bypass_);
  return control;
}

void ExpertPlanner::PlanBypass(const Observation& observation) {
  const DenseRoute& route = *observation.dense_route;
  const auto& points = route.points;
  const EgoState& ego = observation.ego;
  const size_t start = follower_.index();
  const double s_ego = arc_[start];
  const size_t scan_end = IndexAt(arc_, s_ego + params_.bypass_detect_range + 10.0) + 1;
  const double ego_half_width = ego.width / 2.0;

  struct Blocker {
    size_t actor{0};
    double s_first{0.0};  // m of arc: the footprint's rear and front along the route
    double s_last{0.0};
    double low{0.0};  // m, its right and left edges from the route centre (positive left)
    double high{0.0};
  };
  std::vector<Blocker> blockers;
  const auto& actors = *observation.actors;
  for (size_t a = 0; a < actors.size(); ++a) {
    const ActorView& actor = actors[a];
    // Only the scenario's stopped obstacles: background traffic queues and starts again.
    if (actor.background || actor.kind == ActorKind::kPedestrian) continue;
    if (Norm(actor.velocity) > 0.3) continue;
    if (Distance(actor.pose.position, ego.pose.position) > params_.bypass_detect_range + 20.0) {
      continue;
    }
    const RouteProjection p = Project(route, start, scan_end, actor.pose.position);
    if (!p.found || std::abs(p.local.x) > 3.0 || points[p.index].in_junction) continue;
    const double relative = actor.pose.heading - points[p.index].pose.heading;
    const double half_lateral = actor.length / 2.0 * std::abs(std::sin(relative)) +
                                actor.width / 2.0 * std::abs(std::cos(relative));
    const double half_along = actor.length / 2.0 * std::abs(std::cos(relative)) +
                              actor.width / 2.0 * std::abs(std::sin(relative));
    Blocker b{a, arc_[p.index] + p.local.x - half_along, arc_[p.index] + p.local.x + half_along,
              p.local.y - half_lateral, p.local.y + half_lateral};
    // Only what the leader search would stop for: elsewhere the route already clears it.
    const double reach = params_.corridor_half_width + actor.width / 2.0;
    bool in_corridor = false;
    for (size_t i = start; i < scan_end && i < points.size() && !in_corridor; ++i) {
      in_corridor = Distance(actor.pose.position, points[i].pose.position) < reach;
    }
    if (!in_corridor) continue;
    if (b.s_first - s_ego < ego.length / 2.0 || b.s_first - s_ego > params_.bypass_detect_range) {
      continue;
    }
    blockers.push_back(b);
  }
  if (blockers.empty()) return;
  std::sort(blockers.begin(), blockers.end(),
            [](const Blocker& x, const Blocker& y) { return x.s_first < y.s_first; });

  // Obstacles closer together than a car can slot in between are passed in one go.
  const bool pass_left = (blockers[0].low + blockers[0].high) / 2.0 < 0.0;
  double s_last = blockers[0].s_last;
  double edge = pass_left ? blockers[0].high : blockers[0].low;
  std::vector<size_t> cluster{blockers[0].actor};
  for (size_t k = 1; k < blockers.size(); ++k) {
    if (blockers[k].s_first - s_last > 12.0) break;
    s_last = std::max(s_last, blockers[k].s_last);
    edge = pass_left ? std::max(edge, blockers[k].high) : std::min(edge, blockers[k].low);
    cluster.push_back(blockers[k].actor);
  }
  const double offset = pass_left ? edge + ego_half_width + params_.bypass_margin
                                  : edge - ego_half_width - params_.bypass_margin;
  if (std::abs(offset) > 4.5) return;  // more than a lane: not a pass we can make

  const double s_first = blockers[0].s_first;
  LateralProfile profile;
  profile.offset = offset;
  profile.full_start = std::max(IndexAt(arc_, s_first - ego.length),
                                IndexAt(arc_, s_ego + params_.bypass_ramp / 2.0));
  profile.full_end = IndexAt(arc_, s_last + ego.length + 1.0);
  profile.ramp_in_start =
      std::max(start, IndexAt(arc_, arc_[profile.full_start] - params_.bypass_ramp));
  profile.ramp_out_end = IndexAt(arc_, arc_[profile.full_end] + params_.bypass_ramp);
  if (profile.ramp_in_start >= profile.full_start) profile.ramp_in_start = start;
  // Junctions and the route's own lane changes are not places to swerve.
  for (size_t i = profile.ramp_in_start; i <= profile.ramp_out_end && i < points.size(); ++i) {
    const RoadOption option = points[i].option;
    if (points[i].in_junction || option == RoadOption::kChangeLaneLeft ||
        option == RoadOption::kChangeLaneRight) {
      return;
    }
  }
  if (BypassIsClear(observation, profile, cluster)) {
    bypass_ = profile;
  } else {
    waiting_for_gap_ = true;
    wait_index_ = profile.full_start;
  }
}

bool ExpertPlanner::BypassIsClear(const Observation& observation, const LateralProfile& profile,
                                  const std::vector<size_t>& cluster) const {
  const DenseRoute& route = *observation.dense_route;
  const EgoState& ego = observation.ego;
  const size_t start = follower_.index();
  const double s_ego = arc_[start];
  const double s_exit = arc_[profile.full_end];
  // Time to reach the exit accelerating at 1.5 m/s^2 up to the bypass speed.
  const double v0 = std::max(ego.forward_speed(), 0.0);
  const double v_max = std::max(params_.bypass_speed, v0);
  const double distance = s_exit - s_ego;
  const double t_accelerate = (v_max - v0) / 1.5;
  const double d_accelerate = v0 * t_accelerate + 0.75 * t_accelerate * t_accelerate;
  const double t_exit = distance <= d_accelerate ? (-v0 + std::sqrt(v0 * v0 + 3.0 * distance)) / 1.5
                                                 : t_accelerate + (distance - d_accelerate) / v_max;
  const size_t first = start > 40 ? start - 40 : 0;
  const size_t last = IndexAt(arc_, s_exit + 150.0) + 1;
  const auto& actors = *observation.actors;
  for (size_t a = 0; a < actors.size(); ++a) {
    if (std::find(cluster.begin(), cluster.end(), a) != cluster.end()) continue;
    const ActorView& actor = actors[a];
    if (actor.kind == ActorKind::kPedestrian) continue;
    const RouteProjection p = Project(route, first, last, actor.pose.position);
    if (!p.found) continue;
    const double lateral = p.local.y;
    const bool on_pass_side = profile.offset > 0.0 ? lateral > 0.8 : lateral < -0.8;
    if (!on_pass_side || std::abs(lateral) > std::abs(profile.offset) + 4.0) continue;
    const double s_actor = arc_[p.index] + p.local.x;
    const double along = Dot(actor.velocity, route.points[p.index].pose.Forward());
    if (along < -0.5) {
      if (s_actor < s_ego - 5.0) continue;  // already past us
      // Oncoming: it must still be beyond the exit when the ego gets there.
      if (s_actor + along * (t_exit + 1.5) < s_exit + 10.0) return false;
    } else if (along <= 0.5) {
      if (s_actor > s_ego - 5.0 && s_actor < s_exit + 10.0) return false;
    } else {
      if (s_actor < s_ego + 5.0 && s_actor > s_ego - 40.0 && along > v0 + 1.0) return false;
      if (s_actor >= s_ego && s_actor < s_exit + 10.0 && along < v_max) return false;
    }
  }
  return true;
}

ExpertPlanner::Leader ExpertPlanner::FindLeader(const Observation& observation) const {
  const auto& points = observation.dense_route->points;
  const EgoState& ego = observation.ego;
  const size_t start = follower_.index();
  const double ego_half_length = ego.length / 2.0;
  // Arc length from the ego's route point: the ego centre is near points[start].
  const double ego_offset = ego.pose.ToLocal(points[start].pose.position).x;
  Leader leader;
  const DenseRoute& route = *observation.dense_route;

  const auto consider = [&](double arc, double half_length, double along_speed) {
    const double gap = arc + ego_offset - ego_half_length - half_length;
    if (gap < leader.gap) leader = {std::max(gap, 0.0), along_speed};
  };

  if (params_.react_to_actors && observation.actors != nullptr) {
    for (const ActorView& actor : *observation.actors) {
      if (Distance(actor.pose.position, ego.pose.position) > params_.horizon + 10.0) continue;
      const Vec2 predicted = actor.pose.position + actor.velocity * params_.prediction_time;
      const double reach = params_.corridor_half_width + actor.width / 2.0;
      double arc = 0.0;
      for (size_t i = start; i < points.size() && arc < params_.horizon; ++i) {
        if (i > start) arc += Distance(points[i - 1].pose.position, points[i].pose.position);
        const Vec2 p = bypass_.Shifted(route, i);
        if (Distance(actor.pose.position, p) < reach || Distance(predicted, p) < reach) {
          // Behind the ego's front bumper is not ahead (a car beside or behind us).
          if (arc + ego_offset <= ego_half_length * 0.5) break;
          consider(arc, actor.length / 2.0, Dot(actor.velocity, points[i].pose.Forward()));
          break;
        }
      }
    }
  }

  if (waiting_for_gap_ && wait_index_ < arc_.size()) {
    consider(arc_[wait_index_] - arc_[start] - params_.bypass_wait_gap + ego.length, 0.0, 0.0);
  }

  if (params_.react_to_lights && observation.stop_lines != nullptr) {
    const double speed = std::max(ego.forward_speed(), 0.0);
    for (size_t k = 0; k < observation.stop_lines->size(); ++k) {
      const StopLine& line = (*observation.stop_lines)[k];
      const SignalState state = (*observation.signals)[k];
      if (state != SignalState::kRed && state != SignalState::kYellow) continue;
      const Vec2 middle = (line.left + line.right) * 0.5;
      if (Distance(middle, ego.pose.position) > params_.horizon + 10.0) continue;
      double arc = 0.0;
      for (size_t i = start; i < points.size() && arc < params_.horizon; ++i) {
        if (i > start) arc += Distance(points[i - 1].pose.position, points[i].pose.position);
        const bool aligned =
            std::abs(WrapAngle(points[i].pose.heading - line.lane_heading)) < std::numbers::pi / 4;
        if (!aligned || Distance(points[i].pose.position, middle) > 2.0) continue;
        const double gap = arc + ego_offset - ego_half_length - 0.5;
        // Already over the line, or a yellow we cannot stop for comfortably: go on.
        const bool catchable = gap > speed * speed / (2.0 * 4.0);
        if (gap > -0.5 && (state == SignalState::kRed || catchable)) {
          if (gap < leader.gap) leader = {std::max(gap, 0.0), 0.0};
        }
        break;
      }
    }
  }
  return leader;
}

double ExpertPlanner::IdmAcceleration(double speed, double desired_speed,
                                      const Leader& leader) const {
  const double v = std::max(speed, 0.0);
  const double v0 = std::max(desired_speed, 0.1);
  double acceleration = params_.max_acceleration * (1.0 - std::pow(v / v0, 4));
  if (leader.gap < 1e8) {
    const double closing = v - leader.speed;
    const double desired_gap =
        params_.min_gap + v * params_.time_headway +
        v * closing / (2.0 * std::sqrt(params_.max_acceleration * params_.comfortable_braking));
    const double gap = std::max(leader.gap, 0.1);
    acceleration -= params_.max_acceleration * std::pow(std::max(desired_gap, 0.0) / gap, 2);
  }
  return std::clamp(acceleration, -kMaxBraking, params_.max_acceleration);
}

}  // namespace loopbench::agents
