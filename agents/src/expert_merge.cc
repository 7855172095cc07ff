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

namespace {
constexpr double kLaneChangeMinShift = 2.5;  // m sideways: a lane change, not a jog
constexpr double kLaneChangeSlant = 0.08;    // m sideways per m of route: slanting across
constexpr double kLaneChangeJoin = 5.0;      // m between two changes the same way that are one
constexpr double kClearStep = 0.1;           // s between the lane change check's moments
constexpr double kClearAfter = 3.0;          // s after the ego is across that are checked
constexpr double kClearLateral = 0.2;        // m beyond the half widths: beside, not overlapping
constexpr double kClearYieldGap = 2.0;       // m behind the ego to a car that brakes for it
constexpr double kClearStartSpeed = 3.0;     // m/s: slower, the ego speeds up as it goes
constexpr double kClearAcceleration = 2.0;   // m/s^2, likewise
constexpr double kClearLateralAcceleration = 2.0;  // m/s^2 the curve speeds allow, a margin less
constexpr double kSlotSpare = 2.0;                 // m a gap must have beyond the ego and margins
constexpr double kSlotOpenRoad = 3.0;              // m past the margins ahead of / behind all cars
constexpr double kSlotPlanAcceleration = 1.5;      // m/s^2 the ego matches a gap's speed with
}  // namespace

std::vector<RouteLaneChange> FindLaneChanges(const DenseRoute& route) {
  const auto& points = route.points;
  const auto lateral = [&](size_t k) {
    return Dot(points[k].pose.position - points[k - 1].pose.position, points[k - 1].pose.Left());
  };
  const auto slanted = [&](size_t k, double sign) {
    const double step = Distance(points[k].pose.position, points[k - 1].pose.position);
    return !points[k].in_junction && !points[k - 1].in_junction && step > 1e-6 &&
           sign * lateral(k) >= kLaneChangeSlant * step;
  };
  std::vector<RouteLaneChange> changes;
  std::vector<double> arc(points.size(), 0.0);
  for (size_t i = 1; i < points.size(); ++i) {
    arc[i] = arc[i - 1] + Distance(points[i - 1].pose.position, points[i].pose.position);
  }
  size_t i = 1;
  while (i < points.size()) {
    const double sign = lateral(i) > 0.0 ? 1.0 : -1.0;
    if (!slanted(i, sign)) {
      ++i;
      continue;
    }
    RouteLaneChange change{i - 1, i, 0.0};
    while (change.end < points.size() && slanted(change.end, sign)) {
      change.shift += lateral(change.end);
      ++change.end;
    }
    --change.end;
    i = change.end + 1;
    if (!changes.empty() && changes.back().shift * change.shift > 0.0 &&
        arc[change.start] - arc[changes.back().end] < kLaneChangeJoin) {
      changes.back().end = change.end;
      changes.back().shift += change.shift;
    } else {
      changes.push_back(change);
    }
  }
  std::erase_if(changes,
                [](const RouteLaneChange& c) { return std::abs(c.shift) < kLaneChangeMinShift; });
  return changes;
}

bool LaneChangeIsClear(const std::vector<LaneCar>& cars, const LaneChangeManoeuvre& manoeuvre) {
  const LaneChangeManoeuvre& m = manoeuvre;
  // The cubic profile's sharpest bend (6 shift / distance^2) caps the speed across it.
  const double bend = 6.0 * std::abs(m.shift - m.ego_d) / std::pow(std::max(m.distance, 1.0), 2);
  const double bend_speed = std::sqrt(kClearLateralAcceleration / std::max(bend, 1e-6));
  double v = std::min(std::max(m.ego_speed, 0.0), bend_speed);
  const bool speeds_up = v < kClearStartSpeed;
  const double top = std::min(std::max(m.top_speed, v), std::max(bend_speed, v));
  double moved = std::max(m.done, 0.0);
  double across_at = -1.0;
  for (double t = 0.0; t < 60.0; t += kClearStep) {
    const double u = std::clamp(moved / std::max(m.distance, 1.0), 0.0, 1.0);
    const double d = m.ego_d + (m.shift - m.ego_d) * u * u * (3.0 - 2.0 * u);  // as planned
    if (u >= 1.0 && across_at < 0.0) across_at = t;
    if (across_at >= 0.0 && t > across_at + kClearAfter) return true;
    const double s = m.ego_s + moved - std::max(m.done, 0.0);
    for (const LaneCar& car : cars) {
      if (std::abs(car.d - d) >= (car.width + m.ego_width) / 2.0 + kClearLateral) continue;
      const double car_s = car.s + car.speed * t;
      const double gap = std::abs(car_s - s) - (car.length + m.ego_length) / 2.0;
      const double need = car_s >= s   ? FrontMargin(car.speed)
                          : car.yields ? kClearYieldGap
                                       : RearMargin(car.speed);
      if (gap < need) return false;
    }
    if (speeds_up) v = std::min(top, v + kClearAcceleration * kClearStep);
    moved += v * kClearStep;
  }
  return false;  // never across (standing still)
}

double SlotError(const LaneSlot& slot, double ego_s, double ego_speed) {
  const double dv = slot.speed - ego_speed;
  return slot.s - ego_s + dv * std::abs(dv) / (2.0 * kSlotPlanAcceleration);
}

LaneSlot ChooseLaneSlot(const std::vector<LaneCar>& cars, double ego_s, double ego_speed,
                        double ego_length, std::optional<ActorId> keep) {
  constexpr double kKeepBonus = 10.0;  // m a new gap must be better by than the one kept
  std::vector<const LaneCar*> sorted;
  for (const LaneCar& car : cars) sorted.push_back(&car);
  std::sort(sorted.begin(), sorted.end(),
            [](const LaneCar* a, const LaneCar* b) { return a->s > b->s; });
  const double half = ego_length / 2.0;
  LaneSlot best;
  double best_distance = 1e18;
  LaneSlot kept;
  double kept_distance = 1e18;
  for (size_t k = 0; k <= sorted.size(); ++k) {
    const LaneCar* front = k > 0 ? sorted[k - 1] : nullptr;
    const LaneCar* rear = k < sorted.size() ? sorted[k] : nullptr;
    const double lo =
        rear == nullptr ? -1e18 : rear->s + rear->length / 2.0 + RearMargin(rear->speed) + half;
    const double hi =
        front == nullptr ? 1e18 : front->s - front->length / 2.0 - FrontMargin(front->speed) - half;
    if (hi - lo < kSlotSpare) continue;
    LaneSlot slot;
    slot.found = front != nullptr && rear != nullptr;
    if (front != nullptr && rear != nullptr) {
      slot.s = (lo + hi) / 2.0;
      slot.speed = std::min(front->speed, rear->speed);
    } else if (rear != nullptr) {
      slot.s = lo + kSlotOpenRoad;
      slot.speed = rear->speed;
    } else if (front != nullptr) {
      slot.s = hi - kSlotOpenRoad;
      slot.speed = front->speed;
    } else {
      slot.s = ego_s;
      slot.speed = ego_speed;
    }
    slot.found = true;
    if (rear != nullptr) slot.rear = rear->id;
    const double distance = std::abs(SlotError(slot, ego_s, ego_speed));
    if (distance < best_distance) {
      best_distance = distance;
      best = slot;
    }
    if (keep.has_value() && slot.rear == *keep) {
      kept = slot;
      kept_distance = distance;
    }
  }
  if (kept.found && kept_distance < best_distance + kKeepBonus) return kept;
  return best;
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
  return std::find(merge_joining_.begin(), merge_joining_.end(), id) != merge_joining_.end() ||
         std::find(lane_change_.cars.begin(), lane_change_.cars.end(), id) !=
             lane_change_.cars.end();
}

bool ExpertPlanner::InMergeFlow(ActorId id) const {
  return merge_active_ &&
         std::find(merge_flow_.begin(), merge_flow_.end(), id) != merge_flow_.end();
}

double ExpertPlanner::MergeAcceleration(const Observation& observation, double desired_speed) {
  // Moving across into a gap HoldLaneChange chose: its pace only (the merge logic would take
  // background cars in the new lane for cars joining beside the ego, and brake for them).
  if (lane_change_.mode == expert::LaneChangeState::Mode::kPlanned) {
    merge_joining_.clear();
    merge_flow_.clear();
    merge_active_ = false;
    merge_floor_ = -1e9;
    merge_keep_speed_ = 0.0;
    return lane_change_.acceleration;
  }
  return std::min(MergeGapAcceleration(observation, desired_speed), lane_change_.acceleration);
}

double ExpertPlanner::MergeGapAcceleration(const Observation& observation, double desired_speed) {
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
    // The cars of the lanes a held lane change moves into are HoldLaneChange's.
    if (std::find(lane_change_.cars.begin(), lane_change_.cars.end(), actor.id) !=
        lane_change_.cars.end()) {
      continue;
    }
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

namespace {
constexpr double kDecisionTime = 2.0;   // s before the route's lane change it is decided
constexpr double kDecisionMin = 20.0;   // m, likewise at least
constexpr double kAcrossAlready = 0.8;  // m across from the old lane: the change has begun
constexpr double kOtherLane = 1.6;      // m sideways from the old lane: a car in another one
constexpr double kBeyondTarget = 2.0;   // m past the new lane's centre where cars count
constexpr double kCarRange = 80.0;      // m ahead and behind where they count
constexpr double kCarHeading = 0.6;     // rad from the lane's heading: going its way
// m before a junction or the route's end where the ego is across: the curve speeds look 30 m
// ahead, and a sharp junction must not slow the ego while it is still beside the lane it left.
constexpr double kDeadlineMargin = 30.0;
constexpr double kMinChangeDistance = 20.0;  // m of road a lane change takes at least
// s a lane change takes: base plus per lane width moved across. With the smooth (cubic)
// profile the curve speed then stays above the ego's speed (a 2.5 m/s^2 lateral limit).
constexpr double kChangeTimeBase = 2.0;
constexpr double kChangeTimePerLane = 1.5;
constexpr double kSlotGain = 0.3;       // 1/s^2: acceleration per m of SlotError
constexpr double kSlotSpeedGain = 0.8;  // 1/s: acceleration per m/s off its speed
constexpr double kSlotBraking = 3.0;    // m/s^2 at most to line up
constexpr double kStopMargin = 2.0;     // m before the last place to start across
}  // namespace

const Observation& ExpertPlanner::HoldLaneChange(const Observation& observation) {
  using Mode = expert::LaneChangeState::Mode;
  expert::LaneChangeState& state = lane_change_;
  state.acceleration = 1e9;
  state.cars.clear();
  if (!params_.merge_into_gaps || !params_.react_to_actors || observation.dense_route == nullptr ||
      observation.dense_route->points.size() < 2) {
    return observation;
  }
  const DenseRoute& route = *observation.dense_route;
  const auto& points = route.points;
  if (state.route != &route || state.route_size != points.size()) {
    state = {};
    state.route = &route;
    state.route_size = points.size();
    state.changes = expert::FindLaneChanges(route);
    state.arc.assign(points.size(), 0.0);
    for (size_t i = 1; i < points.size(); ++i) {
      state.arc[i] =
          state.arc[i - 1] + Distance(points[i - 1].pose.position, points[i].pose.position);
    }
  }
  const EgoState& ego = observation.ego;
  const auto use_route = [&]() -> const Observation& {
    if (state.mode == Mode::kHold || state.mode == Mode::kPlanned) arc_route_ = nullptr;
    state.mode = Mode::kNone;
    return observation;
  };
  // The ego's place on the route (the planned route has the same indices).
  const size_t around = follower_.index();
  const size_t first = around > 200 ? around - 200 : 0;
  const expert::RouteProjection ego_at =
      expert::Project(route, first, std::min(around + 200, points.size()), ego.pose.position);
  const double s_ego = state.arc[ego_at.index] + ego_at.local.x;
  while (state.next < state.changes.size()) {
    const expert::RouteLaneChange& c = state.changes[state.next];
    const double done_at = state.mode == Mode::kPlanned || state.mode == Mode::kHold
                               ? state.plan_start + state.plan_distance
                               : state.arc[c.end];
    if (s_ego < done_at) break;
    ++state.next;
    use_route();
  }
  if (state.next >= state.changes.size() || observation.actors == nullptr) return use_route();
  const expert::RouteLaneChange& change = state.changes[state.next];
  // Sideways offset of the route from the old lane's centre line, by index.
  const auto offset_at = [&](size_t i) {
    if (i <= change.start) return 0.0;
    if (i >= change.end) return change.shift;
    double sum = 0.0;
    for (size_t k = change.start + 1; k <= i; ++k) {
      sum += Dot(points[k].pose.position - points[k - 1].pose.position, points[k - 1].pose.Left());
    }
    return sum;
  };
  const double speed = std::max(ego.forward_speed(), 0.0);
  const double ego_d = ego_at.local.y + offset_at(ego_at.index);
  if (state.mode == Mode::kNone) {
    if (state.arc[change.start] - s_ego > std::max(kDecisionMin, kDecisionTime * speed)) {
      return observation;
    }
  }
  if (state.mode == Mode::kNone || state.mode == Mode::kRoute) {
    if (std::abs(ego_d) > kAcrossAlready) {
      state.mode = Mode::kRoute;  // already on its way across: the route's own change
      return observation;
    }
  }
  // By when the ego must be across: before the next junction, the next lane change or the end.
  size_t deadline = change.end;
  while (deadline + 1 < points.size() && !points[deadline].in_junction) ++deadline;
  double deadline_arc = state.arc[deadline] - kDeadlineMargin;
  if (state.next + 1 < state.changes.size()) {
    deadline_arc = std::min(deadline_arc, state.arc[state.changes[state.next + 1].start]);
  }
  deadline_arc = std::max(deadline_arc, state.arc[change.end]);

  // The cars in the lanes moved into (and across), in the old lane's frame.
  const double sign = change.shift > 0.0 ? 1.0 : -1.0;
  const size_t low = expert::IndexAt(state.arc, s_ego - kCarRange);
  const size_t high = expert::IndexAt(state.arc, s_ego + kCarRange) + 1;
  std::vector<expert::LaneCar> cars;
  std::vector<expert::LaneCar> background;
  for (const ActorView& actor : *observation.actors) {
    if (actor.kind != ActorKind::kVehicle) continue;
    const expert::RouteProjection at = expert::Project(route, low, high, actor.pose.position);
    if (!at.found) continue;
    const Pose2& lane = points[at.index].pose;
    const double along = Dot(actor.velocity, lane.Forward());
    const bool moving = Norm(actor.velocity) > 1.0;
    if (moving && std::abs(WrapAngle(std::atan2(actor.velocity.y, actor.velocity.x) -
                                     lane.heading)) > kCarHeading) {
      continue;
    }
    expert::LaneCar car;
    car.id = actor.id;
    car.s = state.arc[at.index] + at.local.x;
    car.d = at.local.y + offset_at(at.index);
    car.speed = std::max(along, 0.0);
    car.length = actor.length;
    car.width = actor.width;
    car.yields = actor.background;
    const double across = sign * car.d;
    if (across < kOtherLane || across > std::abs(change.shift) + kBeyondTarget) continue;
    if (std::abs(car.s - s_ego) > kCarRange) continue;
    // Background traffic brakes for the ego and waits for it: holding back for it would wait
    // for good. It is only kept behind while moving across (below).
    (car.yields ? background : cars).push_back(car);
  }

  const double lanes = std::abs(change.shift - ego_d) / params_.lane_width;
  const double wanted_distance =
      std::max(kMinChangeDistance, speed * (kChangeTimeBase + kChangeTimePerLane * lanes));
  const double distance =
      std::max(kMinChangeDistance, std::min(wanted_distance, deadline_arc - s_ego));
  const double top_speed = std::max(points[ego_at.index].speed_limit, 1.0);
  // A move across is checked again until the ego is a little way over (a car may have come).
  constexpr double kAbortUntil = 0.3;  // m across from where it began
  const bool may_abort =
      state.mode == Mode::kPlanned && std::abs(ego_d - state.plan_from) < kAbortUntil;
  if (state.mode != Mode::kPlanned || may_abort) {
    expert::LaneChangeManoeuvre m;
    m.ego_s = s_ego;
    m.ego_d = state.mode == Mode::kPlanned ? state.plan_from : ego_d;
    m.ego_speed = speed;
    m.ego_length = ego.length;
    m.ego_width = ego.width;
    m.shift = change.shift;
    if (state.mode == Mode::kPlanned) m.done = s_ego - state.plan_start;
    m.distance =
        state.mode == Mode::kPlanned ? state.plan_distance
        : state.mode == Mode::kHold
            ? distance
            : std::max(state.arc[change.end] - std::max(s_ego, state.arc[change.start]), 1.0);
    m.top_speed = top_speed;
    for (const expert::LaneCar& car : cars) {
      if (car.speed > 0.5) m.top_speed = std::min(m.top_speed, std::max(car.speed, 1.0));
    }
    const bool clear = expert::LaneChangeIsClear(cars, m);
    if (clear && state.mode == Mode::kPlanned) {
      // Still clear: go on across.
    } else if (clear) {
      if (state.mode == Mode::kNone || state.mode == Mode::kRoute) {
        state.mode = Mode::kRoute;  // the route's own change has room
        return observation;
      }
      state.mode = Mode::kPlanned;
      state.plan_start = s_ego;
      state.plan_distance = distance;
      state.plan_from = ego_d;
      state.deadline = deadline;
      state.planned.points.clear();
      arc_route_ = nullptr;
    } else if (state.mode != Mode::kHold) {
      state.mode = Mode::kHold;
      state.plan_start = std::max(deadline_arc - kMinChangeDistance, state.arc[change.start]);
      state.plan_distance = deadline_arc - state.plan_start;
      state.plan_from = 0.0;
      state.deadline = deadline;
      state.planned.points.clear();
      arc_route_ = nullptr;
    }
  }
  // The route driven: the old lane up to plan_start, then across over plan_distance.
  if (state.planned.points.empty()) {
    state.planned = route;
    for (size_t i = change.start + 1; i < points.size(); ++i) {
      const double u = std::clamp(
          (state.arc[i] - state.plan_start) / std::max(state.plan_distance, 1.0), 0.0, 1.0);
      const double progress = u * u * (3.0 - 2.0 * u);  // smooth in and out
      const double wanted = state.plan_from + (change.shift - state.plan_from) * progress;
      const double move = wanted - offset_at(i);
      if (std::abs(move) < 1e-9 && i >= change.end && progress >= 1.0) break;
      state.planned.points[i].pose.position =
          points[i].pose.position + points[i].pose.Left() * move;
    }
  }
  for (const expert::LaneCar& car : cars) state.cars.push_back(car.id);

  if (state.mode == Mode::kHold) {
    // Line up with the gap nearest to the ego at its speed; stop short of the last place to
    // start across if none has come by then.
    const expert::LaneSlot slot =
        expert::ChooseLaneSlot(cars, s_ego, speed, ego.length, state.slot);
    state.slot = slot.rear;
    double a = params_.max_acceleration;
    if (slot.found && !cars.empty()) {
      a = std::clamp(
          kSlotGain * expert::SlotError(slot, s_ego, speed) + kSlotSpeedGain * (slot.speed - speed),
          -kSlotBraking, params_.max_acceleration);
    }
    const double to_stop = state.plan_start - kStopMargin - s_ego;
    if (to_stop < speed * speed / (2.0 * kSlotBraking) + kStopMargin) {
      a = std::min(a, -speed * speed / (2.0 * std::max(to_stop, 0.3)));
    }
    state.acceleration = std::clamp(a, -kMaxBraking, params_.max_acceleration);
    if (to_stop < kStopMargin) state.acceleration = std::min(state.acceleration, -kSlotBraking);
  } else {
    // Moving across: follow the nearest car ahead in those lanes with a merge's headway. These
    // cars (background ones too) are this logic's, not the crossing logic's: it would stop the
    // ego half across for a car in the lane it moves into.
    cars.insert(cars.end(), background.begin(), background.end());
    for (const expert::LaneCar& car : background) state.cars.push_back(car.id);
    const expert::LaneCar* front = nullptr;
    for (const expert::LaneCar& car : cars) {
      if (car.s > s_ego && (front == nullptr || car.s < front->s)) front = &car;
    }
    if (front != nullptr) {
      const double gap = front->s - s_ego - (front->length + ego.length) / 2.0;
      const double a = params_.max_acceleration;
      const double wanted =
          kMergeMinGap + speed * kMergeHeadway +
          speed * (speed - front->speed) / (2.0 * std::sqrt(a * params_.comfortable_braking));
      state.acceleration = std::clamp(
          a - a * std::pow(std::max(wanted, 0.0) / std::max(gap, 0.1), 2), -kMaxBraking, a);
    }
  }
  lane_change_observation_ = observation;
  lane_change_observation_.dense_route = &state.planned;
  return lane_change_observation_;
}

}  // namespace loopbench::agents
