// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include "expert_planner.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "expert_geometry.h"

namespace loopbench::agents {

using expert::IndexAt;

namespace {
constexpr double kMovingPartner = 0.5;  // m/s: slower gap partners are taken as standing
// m/s^2 counted on to stop at a red that came with the front already over the line.
constexpr double kRedOverLineBraking = 6.0;
}  // namespace

void ExpertPlanner::Reset(std::uint64_t /*seed*/) {
  follower_ = RouteFollower{};
  bypass_ = LateralProfile{};
  arc_.clear();
  arc_route_ = nullptr;
  waiting_for_gap_ = false;
  wait_index_ = 0;
  held_since_ = 0.0;
  tracks_.clear();
  streams_.clear();
  stops_done_.clear();
  yielding_.clear();
  passing_.clear();
  emergency_ = ActorId{};
  standing_since_ = -1.0;
  gap_ = {};
  gap_partners_.clear();
  merge_joining_.clear();
  merge_flow_.clear();
  merge_active_ = false;
  merge_floor_ = -1e9;
  merge_gap_front_.reset();
  merge_keep_speed_ = 0.0;
  merge_arc_ = 0.0;
  merge_followers_.clear();
  lane_change_ = {};
}

VehicleControl ExpertPlanner::Step(const Observation& route_observation) {
  // A lane change the route makes may wait for a gap: the route driven (expert_merge.cc).
  const Observation& observation = HoldLaneChange(route_observation);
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
  KeepBypassPastMovers(observation);
  emergency_wait_speed_ = 1e9;
  if (params_.yield_to_emergency && params_.react_to_actors && observation.actors != nullptr &&
      !route.points.empty()) {
    YieldToEmergency(observation);
  }
  if (bypass_.offset != 0.0 && follower_.index() >= bypass_.ramp_out_end) {
    bypass_ = LateralProfile{};
    emergency_ = ActorId{};
  }
  waiting_for_gap_ = false;
  if (ego.forward_speed() >= 1.0) held_since_ = observation.time;
  // Only once held up: where the route itself leads past an obstacle, no swerve is needed.
  if (params_.bypass_obstacles && params_.react_to_actors && bypass_.offset == 0.0 &&
      observation.actors != nullptr && !route.points.empty()) {
    PlanBypass(observation, observation.time - held_since_ >= params_.bypass_hold_time);
  }
  const double speed = ego.forward_speed();
  const double limit_speed = follower_.CurveSpeed(route, 30.0, 1e9);  // limits only, 30 m ahead
  const double route_speed =
      std::min(limit_speed, expert::SpanCurveSpeed(route, follower_.index()));
  double desired_speed = route_speed;
  if (bypass_.offset != 0.0) {
    // Pulling out from close behind the obstacle: slowly, so the car turns within the ramp.
    const bool pulling_out = follower_.index() < bypass_.full_start && emergency_.is_null();
    const double cap =
        pulling_out ? PullOutSpeed(bypass_, !passing_.empty()) : params_.bypass_speed;
    desired_speed = std::min(desired_speed, cap);
  }
  desired_speed = std::min(desired_speed, emergency_wait_speed_);
  if (params_.slow_when_occluded && params_.react_to_actors) {
    desired_speed = std::min(desired_speed, OcclusionSpeedCap(observation));
  }
  UpdateTracks(observation);
  if (speed < 0.1) {
    if (standing_since_ < 0.0) standing_since_ = observation.time;
  } else {
    standing_since_ = -1.0;
  }
  const double merge_acceleration = params_.react_to_actors && params_.merge_into_gaps
                                        ? MergeAcceleration(observation, desired_speed)
                                        : 1e9;
  Leader leader = FindLeader(observation);
  const auto nearer = [&leader](const Leader& other) {
    if (other.gap < leader.gap) leader = other;
  };
  if (params_.stop_at_stop_signs) nearer(StopSignLeader(observation));
  if (params_.react_to_actors && observation.actors != nullptr) nearer(MergeLeader(observation));
  Leader conflict;
  if (params_.yield_to_crossing && params_.react_to_actors) {
    conflict = ConflictLeader(observation, desired_speed < route_speed - 0.1 ? desired_speed : 1e9);
    nearer(conflict);
  }
  // Keeping ahead of a merging car that will not brake for the ego outranks the curve speed
  // (and an occlusion's caution), as does keeping ahead of the cars of a flow joined at a
  // junction (expert_junction.cc).
  if (gap_.committed) desired_speed = std::max(desired_speed, gap_.keep_speed);
  if (gap_.committed && gap_.brisk_curves) {
    desired_speed = std::max(
        desired_speed, std::min({limit_speed,
                                 expert::SpanCurveSpeed(route, follower_.index(), 30.0,
                                                        expert::kBriskCurveLateralAcceleration),
                                 emergency_wait_speed_}));
  }
  double acceleration = IdmAcceleration(speed, std::max(desired_speed, merge_keep_speed_), leader);
  // A gap taken across or into other traffic is driven through at the pace its timing was
  // weighed for (expert_junction.cc). Not when something ahead (a leader, a red light) already
  // holds the ego back.
  // A car ahead that pulls away (the front of a gap in a flow merged into) does not either:
  // IDM's headway to it is no reason to be caught by the car behind the gap.
  const bool pulling_away = leader.gap < 1e8 && leader.gap > 0.5 && leader.speed > speed + 1.0;
  if (gap_.committed && speed < desired_speed - 0.5 &&
      (pulling_away || (acceleration > 0.0 &&
                        acceleration >= IdmAcceleration(speed, desired_speed, Leader{}) - 0.1))) {
    acceleration = gap_.acceleration;
  }
  // A pass around obstacles through a gap in the traffic of the lane it uses is driven briskly,
  // as its gap check (BypassIsClear) counts on; not when something ahead holds the ego back.
  if (bypass_.offset != 0.0 && !bypass_cluster_.empty() && passing_.empty() &&
      emergency_.is_null() && acceleration > 0.0 && speed < desired_speed - 0.5 &&
      acceleration >= IdmAcceleration(speed, desired_speed, Leader{}) - 0.1) {
    acceleration = std::max(acceleration, expert::kGoAcceleration);
  }
  // Inside a path an actor is about to reach: out of it, above a cautious speed cap too.
  if (gap_.clearing && leader.gap > params_.min_gap + 2.0 * speed &&
      speed < route.points[follower_.index()].speed_limit) {
    acceleration = std::max(acceleration, expert::kGoAcceleration);
  }
  // Merging (expert_merge.cc): the gap chosen among the cars joining the route bounds it.
  acceleration = std::min(acceleration, merge_acceleration);
  // Speeding up to keep ahead of a flow car never overrides giving way to a crossing one.
  if (acceleration > -1.0 && conflict.gap > 1e8) {
    acceleration = std::max(acceleration, merge_floor_);
  }
  VehicleControl control = AccelerationToControl(acceleration, speed);
  // Hold still firmly once stopped behind something, instead of creeping.
  if (speed < 0.3 && acceleration < 0.0) control.brake = 1.0;
  control.steer = follower_.PurePursuitSteer(route, ego, bypass_);
  return control;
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
      if (IsMergePartner(actor.id) || InMergeFlow(actor.id)) continue;  // expert_merge.cc
      // Behind the ego's centre, it is no leader however fast it comes (its predicted place may
      // be ahead): a follower, or a car passing beside.
      if (ego.pose.ToLocal(actor.pose.position).x < 0.0) continue;
      const Vec2 predicted = actor.pose.position + actor.velocity * params_.prediction_time;
      // Vehicles and cyclists on the move; walkers stay leaders.
      const bool committed_partner =
          gap_.committed && actor.kind == ActorKind::kVehicle &&
          Norm(actor.velocity) > kMovingPartner &&
          std::find(gap_partners_.begin(), gap_partners_.end(), actor.id) != gap_partners_.end();
      const double reach = params_.corridor_half_width + actor.width / 2.0;
      double arc = 0.0;
      for (size_t i = start; i < points.size() && arc < params_.horizon; ++i) {
        if (i > start) arc += Distance(points[i - 1].pose.position, points[i].pose.position);
        const Vec2 p = bypass_.Shifted(route, i);
        if (Distance(actor.pose.position, p) < reach || Distance(predicted, p) < reach) {
          // A car of a gap the ego has taken that still crosses the route, rather than drives
          // along it, is the gap acceptance's business (expert_junction.cc), not a leader.
          const double crossing_angle = std::abs(
              WrapAngle(std::atan2(actor.velocity.y, actor.velocity.x) - points[i].pose.heading));
          if (committed_partner && crossing_angle > 0.5) break;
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
      // From a little behind the ego's centre: a line its front is over may be behind it.
      const size_t back = IndexAt(arc_, arc_[start] - ego_half_length);
      double arc = arc_[back] - arc_[start];
      for (size_t i = back; i < points.size() && arc < params_.horizon; ++i) {
        if (i > back) arc += Distance(points[i - 1].pose.position, points[i].pose.position);
        const bool aligned =
            std::abs(WrapAngle(points[i].pose.heading - line.lane_heading)) < std::numbers::pi / 4;
        if (!aligned || Distance(points[i].pose.position, middle) > 2.0) continue;
        const double gap = arc + ego_offset - ego_half_length - 0.5;
        // Already over the line, or a yellow we cannot stop for comfortably: go on.
        const bool catchable = gap > speed * speed / (2.0 * 4.0);
        // A red that comes (with no yellow, as Bench2Drive's light freezer sets it) with the
        // front over the line: stop there if it can before its rear part crosses, which is
        // what running the light counts (CARLA's RunningRedLightTest tests a segment from 0.8
        // of the half length behind the centre to 1 m behind the rear).
        const double front_to_line =
            arc + points[i].pose.ToLocal(middle).x + ego_offset - ego_half_length;
        const double tail_room = front_to_line + 1.8 * ego_half_length - 0.5;  // 0.5 m to spare
        const bool stoppable = tail_room > speed * speed / (2.0 * kRedOverLineBraking);
        if (state == SignalState::kRed && gap <= -0.5 && stoppable) {
          leader = {0.0, 0.0};
          break;
        }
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
