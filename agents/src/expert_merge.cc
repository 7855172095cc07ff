// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// The expert's merging along the road (expert_merge.h): on-ramps, lanes the route moves into,
// flows joining the ego's lane and cars cutting in.
#include "expert_merge.h"

#include <algorithm>
#include <cmath>

#include "expert_geometry.h"
#include "expert_planner.h"

namespace loopbench::agents {

namespace expert {

namespace {
constexpr double kPlanAcceleration = 2.5;  // m/s^2 the gap choice assumes the ego can speed up
constexpr double kKeepMarginScale = 0.6;   // a chosen gap is kept with margins this much smaller
constexpr double kArriveSlack = 0.3;       // s kept between the ego's arrival and the rear car's
}  // namespace

// Flows keep their speed exactly, so a speed-matched merge needs little more than room; these
// are about a zipper merge's 0.2-0.3 s.
double FrontMargin(double speed) { return 1.0 + 0.2 * std::max(speed, 0.0); }
double RearMargin(double speed) { return 1.5 + 0.25 * std::max(speed, 0.0); }

double SpanCurveSpeed(const DenseRoute& route, size_t from, double horizon,
                      double max_lateral_acceleration) {
  constexpr double kSpan = 10.0;  // m, about the pure-pursuit lookahead at 10 m/s
  const auto& points = route.points;
  double speed = 1e9;
  double travelled = 0.0;
  size_t j = from;
  double span = 0.0;
  for (size_t i = from + 1; i < points.size() && travelled < horizon; ++i) {
    const double step = Distance(points[i - 1].pose.position, points[i].pose.position);
    travelled += step;
    span = std::max(span - step, 0.0);
    j = std::max(j, i);
    while (j + 1 < points.size() && span < kSpan) {
      span += Distance(points[j].pose.position, points[j + 1].pose.position);
      ++j;
    }
    if (span < 1e-3) break;
    const double curvature =
        std::abs(WrapAngle(points[j].pose.heading - points[i].pose.heading)) / span;
    if (curvature > 1e-4) speed = std::min(speed, std::sqrt(max_lateral_acceleration / curvature));
  }
  return speed;
}

MergeGap ChooseGap(const std::vector<FlowCar>& cars, const MergeSituation& situation,
                   std::optional<ActorId> keep) {
  const double half = situation.ego_length / 2.0;
  const bool merged = situation.ego_arc + half >= situation.merge_arc;
  const auto feasible = [&](size_t k, double scale) {
    const FlowCar* front = k > 0 ? &cars[k - 1] : nullptr;
    const FlowCar* rear = k < cars.size() ? &cars[k] : nullptr;
    if (rear == nullptr) return true;  // behind everyone: wait as long as it takes
    const double lo = rear->arc + rear->length / 2.0 + scale * RearMargin(rear->speed) + half;
    const double hi = front == nullptr ? 1e18
                                       : front->arc - front->length / 2.0 -
                                             scale * FrontMargin(front->speed) - half;
    if (hi < lo) return false;  // the ego does not fit
    if (rear->yields) return situation.ego_arc >= lo - scale * RearMargin(rear->speed);
    // A car behind on the ego's path cannot be let by: the ego keeps ahead of it. One still
    // coming in from the side can be let in.
    if (rear->joined && rear->arc < situation.ego_arc) return true;
    if (merged) return situation.ego_arc >= lo;
    // Before the merge point: the ego must get there before the gap's rear end does, and be up
    // to the rear car's speed by then.
    const double u = std::max(rear->speed, 0.5);
    const double t_close = (situation.merge_arc - lo) / u;
    const double t_min = TravelTime(situation.merge_arc - situation.ego_arc, situation.ego_speed,
                                    kPlanAcceleration, situation.top_speed);
    double t_arrive = t_min;
    if (front != nullptr && front->speed > 0.5) {
      t_arrive = std::max(t_arrive, (situation.merge_arc - hi) / front->speed);
    }
    const double v_arrive =
        std::min(situation.top_speed, situation.ego_speed + kPlanAcceleration * t_arrive);
    const double deficit = std::max(u - v_arrive, 0.0);
    const double slack = deficit * deficit / (2.0 * kPlanAcceleration * u);
    return t_arrive + slack + kArriveSlack <= t_close;
  };
  const auto gap = [&](size_t k) {
    MergeGap g;
    g.found = true;
    if (k > 0) {
      g.front = cars[k - 1].id;
      g.front_arc = cars[k - 1].arc - cars[k - 1].length / 2.0;
      g.front_speed = cars[k - 1].speed;
    }
    if (k < cars.size()) g.rear = cars[k].id;
    return g;
  };
  if (keep.has_value()) {
    for (size_t k = 0; k <= cars.size(); ++k) {
      const ActorId front = k > 0 ? cars[k - 1].id : ActorId{};
      if (front == *keep) {
        if (feasible(k, kKeepMarginScale)) return gap(k);
        break;
      }
    }
  }
  for (size_t k = 0; k <= cars.size(); ++k) {
    if (feasible(k, 1.0)) return gap(k);
  }
  return gap(cars.size());
}

}  // namespace expert

namespace {

constexpr double kPlanAcceleration = 2.5;  // m/s^2 the ego can speed up at
constexpr double kJoinStep = 0.25;         // s between predicted positions
constexpr double kJoinHorizon = 8.0;       // s of prediction
constexpr double kJoinLateral = 0.4;       // m beyond the half widths: touching the ego's path
constexpr double kJoinHeading = 0.6;       // rad from the route's heading: going its way
constexpr double kMaxRouteTurn = 0.8;      // rad the route turns near a join: else a junction turn
constexpr double kMovingSpeed = 1.0;       // m/s: slower vehicles are not merged with
constexpr double kLookAhead = 70.0;        // m of route ahead where joins count
constexpr double kLookBehind = 45.0;       // m of route behind where followers count
constexpr double kMergeHeadway = 0.6;      // s of time gap kept to the car ahead in a merge
constexpr double kMergeMinGap = 2.0;       // m bumper to bumper, likewise
constexpr double kMaxPredictedTurn = 0.8;  // rad over the prediction
constexpr double kAlongRoad = 15.0;        // m past a join where the road's heading is read
constexpr double kSlant = 0.2;             // rad: a car this far off the road's heading bends
constexpr double kMinOverlap = 2.0;        // s on the route's path: a merge, not a crossing
constexpr double kStopBeforeMerge = 2.0;   // m between the ego's bumper and the merge point
constexpr double kFollowerLateral = 3.0;   // m from the route a close follower may stray
constexpr double kFollowerRange = 20.0;    // m behind: a non-yielding follower keeps a merge on

}  // namespace

bool ExpertPlanner::IsMergePartner(ActorId id) const {
  return std::find(merge_joining_.begin(), merge_joining_.end(), id) != merge_joining_.end();
}

bool ExpertPlanner::InMergeFlow(ActorId id) const {
  return merge_active_ &&
         std::find(merge_flow_.begin(), merge_flow_.end(), id) != merge_flow_.end();
}

double ExpertPlanner::MergeAcceleration(const Observation& observation, double desired_speed) {
  merge_joining_.clear();
  merge_flow_.clear();
  merge_active_ = false;
  merge_floor_ = -1e9;
  merge_keep_speed_ = 0.0;
  if (observation.actors == nullptr || arc_.empty()) return 1e9;
  const DenseRoute& route = *observation.dense_route;
  const auto& points = route.points;
  const EgoState& ego = observation.ego;
  const double s_ego = EgoArc(observation);
  const double half = ego.length / 2.0;
  const double speed = std::max(ego.forward_speed(), 0.0);
  const size_t first = expert::IndexAt(arc_, s_ego - kLookBehind);
  const size_t last = expert::IndexAt(arc_, s_ego + kLookAhead) + 1;
  const auto heading_at = [&](double s) { return points[expert::IndexAt(arc_, s)].pose.heading; };

  std::vector<expert::FlowCar> cars;
  double merge_arc = 1e18;
  bool follower_close = false;
  std::vector<ActorId> followers;
  const int steps = static_cast<int>(kJoinHorizon / kJoinStep);
  for (const ActorView& actor : *observation.actors) {
    if (actor.kind != ActorKind::kVehicle || actor.subtype == ActorSubtype::kBicycle) continue;
    const auto track_it = tracks_.find(actor.id);
    if (track_it == tracks_.end()) continue;
    const Track& track = track_it->second;
    if (track.speed < kMovingSpeed) continue;
    if (Distance(actor.pose.position, ego.pose.position) >
        kLookAhead + track.speed * kJoinHorizon) {
      continue;
    }
    Vec2 p = actor.pose.position;
    double heading = track.heading;
    double turned = 0.0;
    double join_arc = 0.0;
    double join_time = -1.0;
    double join_heading = 0.0;
    const bool was_follower = std::find(merge_followers_.begin(), merge_followers_.end(),
                                        actor.id) != merge_followers_.end();
    double left_time = -1.0;
    for (int k = 0; k <= steps; ++k) {
      if (k > 0) {
        const double turn = std::clamp(track.yaw_rate * kJoinStep, -kMaxPredictedTurn - turned,
                                       kMaxPredictedTurn - turned);
        turned += turn;
        heading += turn;
        p = p + Vec2{std::cos(heading), std::sin(heading)} * (track.speed * kJoinStep);
      }
      const expert::RouteProjection r = expert::Project(route, first, last, p);
      if (!r.found || std::abs(r.local.x) > 3.0) continue;
      const double lateral = r.local.y - bypass_.At(r.index);
      // A flow car already following close stays one through the route's jogs.
      const double reach = k == 0 && was_follower ? kFollowerLateral
                                                  : (actor.width + ego.width) / 2.0 + kJoinLateral;
      const bool on_path =
          std::abs(lateral) < reach &&
          std::abs(WrapAngle(heading - points[r.index].pose.heading)) < kJoinHeading;
      if (on_path && join_time < 0.0) {
        join_arc = arc_[r.index] + r.local.x;
        join_time = k * kJoinStep;
        join_heading = heading;
      } else if (!on_path && join_time >= 0.0) {
        left_time = k * kJoinStep;
        break;
      }
    }
    if (join_time < 0.0) continue;
    // A path that only cuts across the route's (a lane the route crosses on the slant) is a
    // crossing, which the junction logic times; a merge stays on it. A car coming in on the
    // slant to a road the route runs straight along (an on-ramp) will bend into the lane: a
    // merge too.
    const bool slanted =
        std::abs(WrapAngle(join_heading - heading_at(join_arc + kAlongRoad))) > kSlant &&
        std::abs(WrapAngle(heading_at(join_arc + kAlongRoad) - heading_at(join_arc))) < kSlant;
    const bool stays = was_follower && join_time == 0.0;
    if (left_time >= 0.0 && left_time - join_time < kMinOverlap && !slanted && !stays) continue;
    heading = join_heading;
    // Where the route turns at the join, it is a junction turn (expert_junction.cc's job).
    if (join_time > 0.0 && std::abs(WrapAngle(heading_at(join_arc + 5.0) -
                                              heading_at(join_arc - 20.0))) > kMaxRouteTurn) {
      continue;
    }
    const double along =
        track.speed *
        std::cos(WrapAngle(heading - points[expert::IndexAt(arc_, join_arc)].pose.heading));
    expert::FlowCar car;
    car.id = actor.id;
    car.arc = join_arc - along * join_time;
    car.speed = along;
    car.length = actor.length;
    car.yields = actor.background;
    // On the path now, or joining it behind the ego: either way it ends up behind in the lane.
    car.joined = join_time == 0.0 || join_arc < s_ego - half;
    if (join_time > 0.0) {
      // Joining ahead of (or beside) the ego: a merge to plan.
      if (join_arc > s_ego - half && join_arc < s_ego + kLookAhead) {
        merge_arc = std::min(merge_arc, join_arc);
        merge_joining_.push_back(actor.id);
      }
    }
    if (car.joined && !actor.background && car.arc < s_ego &&
        car.arc > s_ego - kFollowerRange - half && along > 0.8 * speed) {
      follower_close = true;  // a flow car close behind in the lane will not brake for the ego
      followers.push_back(actor.id);
    }
    if (car.arc > s_ego - kLookBehind && car.arc < s_ego + kLookAhead) cars.push_back(car);
  }
  merge_followers_ = followers;
  if (merge_joining_.empty() && !follower_close) {
    merge_gap_front_.reset();
    return 1e9;
  }
  if (merge_joining_.empty()) merge_arc = s_ego - half;  // in the lane already
  std::sort(cars.begin(), cars.end(),
            [](const expert::FlowCar& a, const expert::FlowCar& b) { return a.arc > b.arc; });
  for (const expert::FlowCar& car : cars) merge_flow_.push_back(car.id);
  merge_active_ = true;

  expert::MergeSituation situation;
  situation.ego_arc = s_ego;
  situation.ego_speed = speed;
  situation.ego_length = ego.length;
  situation.merge_arc = merge_arc;
  situation.top_speed = std::max(desired_speed, 1.0);
  const expert::MergeGap gap = expert::ChooseGap(cars, situation, merge_gap_front_);
  merge_gap_front_ = gap.front;
  merge_arc_ = merge_arc;

  const bool before_merge = s_ego + half < merge_arc;
  // A car behind that will not brake for the ego closes in: keep ahead of it (past a slow
  // curve, if need be) rather than be run into.
  const auto rear = std::find_if(cars.begin(), cars.end(), [&](const expert::FlowCar& c) {
    return !gap.rear.is_null() && c.id == gap.rear;
  });
  if (rear != cars.end() && !rear->yields && rear->speed > speed - 1.0) {
    const double closing = std::max(rear->speed - speed, 0.0);
    const double room = (s_ego - half) - (rear->arc + rear->length / 2.0);
    if (room - expert::RearMargin(rear->speed) <
        closing * closing / (2.0 * kPlanAcceleration) + closing) {
      merge_floor_ = expert::kGoAcceleration;
      merge_keep_speed_ = rear->speed + 1.0;
    }
  }
  if (gap.front.is_null()) {
    // Ahead of every car: go, briskly while one will come up behind at the merge point.
    if (!gap.rear.is_null() && before_merge) merge_floor_ = expert::kGoAcceleration;
    return 1e9;
  }
  double gap_m = gap.front_arc - (s_ego + half);
  double leader_speed = gap.front_speed;
  if (gap_m <= 0.0) {
    if (!before_merge) return -kMaxBraking;  // beside us in the lane: let it in
    // It has yet to pass the merge point: get there a headway after it, slowing (or, if it
    // must, stopping before the point) rather than braking for a car that is not there yet.
    const double to_point = merge_arc - (s_ego + half) - kStopBeforeMerge;
    const double t_front = (merge_arc - gap.front_arc) / std::max(gap.front_speed, 0.5);
    if (to_point > 0.5 && t_front > 0.0) {
      const double wanted_speed = to_point / (t_front + kMergeHeadway);
      return std::clamp(wanted_speed - speed, -4.0, params_.max_acceleration);
    }
    gap_m = std::max(to_point, 0.1);
    leader_speed = 0.0;
  }
  // IDM with a merge's short headway: the ego fits into the gap rather than opening one the
  // car behind (which does not brake) would fill.
  const double v0 = std::max({desired_speed, merge_keep_speed_, 0.1});
  const double a = params_.max_acceleration;
  const double closing = speed - leader_speed;
  const double wanted = kMergeMinGap + speed * kMergeHeadway +
                        speed * closing / (2.0 * std::sqrt(a * params_.comfortable_braking));
  const double acceleration = a * (1.0 - std::pow(speed / v0, 4)) -
                              a * std::pow(std::max(wanted, 0.0) / std::max(gap_m, 0.1), 2);
  return std::clamp(acceleration, -kMaxBraking, a);
}

}  // namespace loopbench::agents
