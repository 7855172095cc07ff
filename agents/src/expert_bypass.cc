// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// The expert's obstacle passing: a sideways shift around stopped scenario obstacles, after a
// gap check against oncoming and same-direction traffic.
#include <algorithm>
#include <cmath>

#include "expert_geometry.h"
#include "expert_planner.h"

namespace loopbench::agents {

using expert::IndexAt;
using expert::Project;
using expert::RouteProjection;
using expert::TravelTime;

namespace {
// m/s while shifting out from close behind an obstacle, over a ramp of kPullOutRamp m (half of
// bypass_ramp); over a longer ramp faster, at the same lateral acceleration, up to kPullOutMax.
constexpr double kPullOutSpeed = 3.0;
constexpr double kPullOutRamp = 5.0;
constexpr double kPullOutMax = 6.0;
// m/s^2 the gap check counts on while pulling out and passing: Step drives a pass at
// kGoAcceleration (3 m/s^2) unless something holds it back; the rest is margin.
constexpr double kPassAcceleration = 2.0;
// m/s^2 counted on when passing moving cyclists, which is driven at the IDM's pace.
constexpr double kMoverPassAcceleration = 1.5;
constexpr double kSlowCyclist = 5.0;        // m/s: slower cyclists in the lane are passed
constexpr double kCyclistPassRange = 25.0;  // m: from this close
constexpr double kAbortRoom = 5.0;  // m behind a cyclist within which a pass is no longer given up
constexpr double kEmergencyRange = 80.0;  // m behind within which an emergency vehicle is let by
constexpr double kEmergencyClear = 8.0;   // m the emergency vehicle's rear must be ahead of ours
constexpr double kLaneChangeRamp = 15.0;  // m over which the ego moves over a lane
constexpr double kLaneChangeGap = 5.0;    // m bumper to bumper kept in the target lane
constexpr double kLaneChangeTime = 3.0;   // s of closing speed the gap must also cover
// An obstacle whose centre is less than this far left of the route is passed on the left, the
// overtaking side (on a two-way road the opposite lane): one on the lane centre, as a
// construction site's sign, leaves no room on the right without leaving the road.
constexpr double kPassRightCentre = 0.5;  // m
// Oncoming scenario cars (Bench2Drive's OppositeActorFlow BasicAgents) brake for a car whose
// centre is in their lane within 10 m + 1.6 v of their front, and speed up again (3 m/s^2) as
// soon as it is not: they hover at that range, closing in as they slow. The expert assumes a
// little less braking than their 4 m/s^2.
constexpr double kOncomingBase = 10.0;        // m
constexpr double kOncomingRatio = 1.6;        // s
constexpr double kOncomingBraking = 3.0;      // m/s^2
constexpr double kOncomingStopRoom = 5.0;     // m bumper to bumper left when both stand
constexpr double kOncomingDriveOff = 3.0;     // m/s^2 with the ego's centre out of range
constexpr double kOncomingLaneHalf = 1.75;    // m: the half width of their lane
constexpr double kAbortBeforeObstacle = 1.0;  // m: a pass is given up only this far behind it
// InvadingTurn: oncoming scenario cars driving over the centre line are let by with a shift
// right inside the ego's lane, just enough for the leader corridor to clear them, never more.
constexpr double kInvadingClear = 0.05;    // m beyond the leader corridor
constexpr double kInvadingMaxShift = 1.0;  // m: a larger intrusion is not kept right of
constexpr double kInvadingRange = 60.0;    // m ahead within which they are looked for
constexpr double kInvadingKeep = 10.0;     // m the shift is held past where the last one was
// Past the obstacles with a car ahead in the lane a pass uses: back in over a short ramp.
constexpr double kBackInClear = 0.5;   // m the ego's rear must be past the obstacles' front
constexpr double kBackInRange = 40.0;  // m ahead within which such a car counts
constexpr double kBackInRamp = 6.0;    // m

/// Whether an oncoming car that brakes for the ego in its lane stops far enough away for the
/// ego to be back in its own lane first: the ego (front at `ego_front`, `v0` m/s) accelerates
/// at kPassAcceleration, to `v_pull` until `pull_end`, then to `v_max`, until its front reaches
/// `back_in`; the car (rear bumper facing the ego at `car_front`) comes at `speed` m/s until the
/// ego is within its detection range with the ego fully shifted, then brakes while the ego is
/// within that (shrinking) range, speeds up again (kOncomingDriveOff) while it is not, and once
/// the ego's centre is out of its lane (ego front at `centre_out`), as sim's flow agents do,
/// while the ego's side may still be in its way.
bool OncomingStopsBeyond(double ego_front, double v0, double v_pull, double pull_end, double v_max,
                         double centre_out, double back_in, double car_front, double speed) {
  constexpr double kDt = 0.05;
  double e = ego_front;
  double v = v0;
  double c = car_front;
  double u = speed;
  for (int step = 0; step < 600 && e < back_in; ++step) {
    const double target = e < pull_end ? v_pull : v_max;
    v = v < target ? std::min(target, v + kPassAcceleration * kDt) : target;
    // It sees the ego only once the ego is well into its lane: from the full shift on.
    if (e >= pull_end && e < centre_out && c - e < kOncomingBase + kOncomingRatio * u) {
      u = std::max(0.0, u - kOncomingBraking * kDt);
    } else if (e >= pull_end) {
      u = std::min(speed, u + kOncomingDriveOff * kDt);
    }
    e += v * kDt;
    c -= u * kDt;
    if (c - e < kOncomingStopRoom) return false;
  }
  return e >= back_in;
}

/// The sideways shift (negative: right, m) that lets oncoming scenario cars over the centre
/// line pass clear of the ego's corridor, and the arc (m) up to which it is needed; 0 when none.
double InvadingShift(const Observation& observation, const std::vector<double>& arc, size_t start,
                     double corridor_half_width, double* s_until) {
  const DenseRoute& route = *observation.dense_route;
  const auto& points = route.points;
  const double s_ego = arc[start];
  const size_t last = IndexAt(arc, s_ego + kInvadingRange) + 1;
  double shift = 0.0;
  for (const ActorView& actor : *observation.actors) {
    if (actor.background || actor.kind != ActorKind::kVehicle) continue;
    if (Distance(actor.pose.position, observation.ego.pose.position) > kInvadingRange + 10.0) {
      continue;
    }
    const RouteProjection p = Project(route, start, last, actor.pose.position);
    if (!p.found || points[p.index].in_junction) continue;
    const double s = arc[p.index] + p.local.x;
    if (s < s_ego) continue;
    // Oncoming, left of the route's centre (in its own lane but over the line), not head-on.
    if (Dot(actor.velocity, points[p.index].pose.Forward()) > -0.5 || p.local.y < 0.5) continue;
    const double needed = p.local.y - (corridor_half_width + actor.width / 2.0 + kInvadingClear);
    if (needed >= 0.0 || needed < -kInvadingMaxShift) continue;
    shift = std::min(shift, needed);
    *s_until = std::max(*s_until, s + actor.length / 2.0 + kInvadingKeep);
  }
  return shift;
}

/// Keeps right of oncoming scenario cars over the centre line: starts the shift in `bypass`
/// (when `keeping` is false and it is 0) or widens and extends it (when `keeping`). Whether
/// the shift is, or now is, such a keep-right.
bool KeepRightOfInvaders(const Observation& observation, const std::vector<double>& arc,
                         size_t start, const ExpertParams& params, bool keeping,
                         LateralProfile* bypass) {
  double s_until = arc[start];
  const double shift = InvadingShift(observation, arc, start, params.corridor_half_width, &s_until);
  if (keeping) {
    // Held while more of them come: as far right as the widest needs, until past the last.
    if (shift < 0.0) {
      bypass->offset = std::min(bypass->offset, shift);
      const size_t until = IndexAt(arc, s_until);
      if (until > bypass->full_end) {
        bypass->full_end = until;
        bypass->ramp_out_end = IndexAt(arc, s_until + params.bypass_ramp);
      }
    }
    return true;
  }
  if (shift >= 0.0 || bypass->offset != 0.0) return false;
  LateralProfile profile;
  profile.offset = shift;
  // Within the lane: no slow pull-out (Step caps the speed before full_start), the shift is
  // small enough for the steering to take at once.
  profile.ramp_in_start = start;
  profile.full_start = start;
  profile.full_end = IndexAt(arc, s_until);
  profile.ramp_out_end = IndexAt(arc, s_until + params.bypass_ramp);
  const auto& points = observation.dense_route->points;
  for (size_t i = start; i <= profile.ramp_out_end && i < points.size(); ++i) {
    if (points[i].in_junction) return false;
  }
  *bypass = profile;
  return true;
}

/// Past the obstacles of a pass with a car ahead in the lane it uses (oncoming, or one that
/// stopped for the ego), the ego steers back in at once, its rear clear of them, instead of
/// along the planned ramp: that car brakes for the ego in its lane, and the ego, held up by it
/// while still shifted, would never get back.
void BackInBeforeOncoming(const Observation& observation, const std::vector<double>& arc,
                          size_t start, LateralProfile* bypass) {
  const EgoState& ego = observation.ego;
  const double s_ego = arc[start];
  // PlanBypass ends the full shift a car length and 1 m past the obstacles' front.
  const double s_obstacles_end = arc[bypass->full_end] - ego.length - 1.0;
  if (start >= bypass->full_end || s_ego - ego.length / 2.0 < s_obstacles_end + kBackInClear) {
    return;
  }
  const DenseRoute& route = *observation.dense_route;
  const size_t last = IndexAt(arc, s_ego + kBackInRange) + 1;
  bool in_the_way = false;
  for (const ActorView& actor : *observation.actors) {
    if (actor.kind != ActorKind::kVehicle) continue;
    if (Distance(actor.pose.position, ego.pose.position) > kBackInRange + 10.0) continue;
    const RouteProjection p = Project(route, start, last, actor.pose.position);
    if (!p.found || arc[p.index] + p.local.x < s_ego) continue;
    const bool on_pass_side = bypass->offset > 0.0 ? p.local.y > 0.8 : p.local.y < -0.8;
    if (on_pass_side && Dot(actor.velocity, route.points[p.index].pose.Forward()) < 0.5) {
      in_the_way = true;
      break;
    }
  }
  if (!in_the_way) return;
  bypass->full_end = start;
  bypass->ramp_out_end = std::max(start + 1, IndexAt(arc, s_ego + kBackInRamp));
}
}  // namespace

void ExpertPlanner::YieldToEmergency(const Observation& observation) {
  const DenseRoute& route = *observation.dense_route;
  const auto& points = route.points;
  const EgoState& ego = observation.ego;
  const size_t start = follower_.index();
  const double s_ego = arc_[start];
  const size_t first = start > 200 ? start - 200 : 0;
  const size_t last = IndexAt(arc_, s_ego + 40.0) + 1;
  const auto& actors = *observation.actors;
  // The emergency vehicle to let by: lights on, in the ego's lane, behind or beside it.
  size_t ev = actors.size();
  double s_ev = 0.0;
  for (size_t a = 0; a < actors.size(); ++a) {
    const ActorView& actor = actors[a];
    if (actor.subtype != ActorSubtype::kEmergency || !actor.lights_on) continue;
    if (Distance(actor.pose.position, ego.pose.position) > kEmergencyRange) continue;
    const RouteProjection p = Project(route, first, last, actor.pose.position);
    if (!p.found) continue;
    const double s = arc_[p.index] + p.local.x;
    const bool tracked = actor.id == emergency_;
    if (!tracked && (std::abs(p.local.y) > 2.0 || s > s_ego + 2.0 ||
                     Dot(actor.velocity, points[p.index].pose.Forward()) < 0.5)) {
      continue;
    }
    ev = a;
    s_ev = s;
    break;
  }
  if (ev == actors.size()) {
    emergency_ = ActorId{};
    return;
  }
  const ActorView& vehicle = actors[ev];
  const bool gone_by = s_ev - vehicle.length / 2.0 > s_ego + ego.length / 2.0 + kEmergencyClear;
  if (!emergency_.is_null() && bypass_.offset != 0.0) {
    // Stay over until it has gone by, then move back as planned.
    if (gone_by) return;
    const size_t needed = IndexAt(arc_, s_ego + kLaneChangeRamp);
    if (needed > bypass_.full_end) {
      bypass_.full_end = needed;
      bypass_.ramp_out_end = IndexAt(arc_, arc_[needed] + kLaneChangeRamp);
    }
    return;
  }
  if (bypass_.offset != 0.0 || gone_by) return;

  LateralProfile profile;
  profile.offset = params_.lane_width;
  profile.ramp_in_start = start;
  profile.full_start = IndexAt(arc_, s_ego + kLaneChangeRamp);
  profile.full_end = IndexAt(arc_, s_ego + kLaneChangeRamp + 10.0);
  profile.ramp_out_end = IndexAt(arc_, arc_[profile.full_end] + kLaneChangeRamp);
  for (size_t i = start; i <= profile.full_end && i < points.size(); ++i) {
    if (points[i].in_junction) return;
  }
  // Gap check in the target lane: nothing beside, nothing closing in too fast from either end.
  const double v0 = std::max(ego.forward_speed(), 0.0);
  const size_t check_last = IndexAt(arc_, s_ego + 80.0) + 1;
  const size_t check_first = start > 100 ? start - 100 : 0;
  for (size_t a = 0; a < actors.size(); ++a) {
    if (a == ev || actors[a].kind == ActorKind::kPedestrian) continue;
    const ActorView& actor = actors[a];
    const RouteProjection p = Project(route, check_first, check_last, actor.pose.position);
    if (!p.found || std::abs(p.local.y - profile.offset) > 2.5) continue;
    const double along = Dot(actor.velocity, points[p.index].pose.Forward());
    if (along < -0.5) continue;  // oncoming traffic is not in a same-direction lane
    const double s = arc_[p.index] + p.local.x;
    const double reach = (actor.length + ego.length) / 2.0 + kLaneChangeGap;
    // No gap yet. One ahead: fall back behind it; one behind keeps its speed, so neither does
    // slowing down help (the next car comes) nor is more than the speed limit allowed.
    if (s >= s_ego) {
      if (s - s_ego < reach + std::max(0.0, v0 - along) * kLaneChangeTime) {
        emergency_wait_speed_ = std::min(emergency_wait_speed_, std::max(along - 2.0, 2.0));
        return;
      }
    } else if (s_ego - s < reach + std::max(0.0, along - v0) * kLaneChangeTime) {
      return;
    }
  }
  bypass_ = profile;
  passing_.clear();
  bypass_cluster_.clear();
  emergency_ = vehicle.id;
}

void ExpertPlanner::PlanBypass(const Observation& observation, bool held) {
  const DenseRoute& route = *observation.dense_route;
  const auto& points = route.points;
  const EgoState& ego = observation.ego;
  const size_t start = follower_.index();
  const double s_ego = arc_[start];
  const size_t scan_end = IndexAt(arc_, s_ego + params_.bypass_detect_range + 10.0) + 1;
  const double ego_half_width = ego.width / 2.0;
  if (KeepRightOfInvaders(observation, arc_, start, params_, false, &bypass_)) {
    passing_.clear();
    bypass_cluster_.clear();
    return;
  }

  struct Blocker {
    size_t actor{0};
    double s_first{0.0};  // m of arc: the footprint's rear and front along the route
    double s_last{0.0};
    double low{0.0};  // m, its right and left edges from the route centre (positive left)
    double high{0.0};
    bool against{false};  // facing against the route (an oncoming car that stopped)
  };
  std::vector<Blocker> blockers;
  const auto& actors = *observation.actors;
  for (size_t a = 0; a < actors.size(); ++a) {
    const ActorView& actor = actors[a];
    // Only the scenario's stopped obstacles (background traffic queues and starts again),
    // once they have held the ego up, and slow cyclists, which are passed as soon as reached.
    if (actor.background || actor.kind == ActorKind::kPedestrian) continue;
    const double actor_speed = Norm(actor.velocity);
    const bool slow_cyclist = actor.subtype == ActorSubtype::kBicycle &&
                              actor_speed < kSlowCyclist &&
                              Distance(actor.pose.position, ego.pose.position) < kCyclistPassRange;
    if (!slow_cyclist && (!held || actor_speed > 0.3)) continue;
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
    Blocker b{a,
              arc_[p.index] + p.local.x - half_along,
              arc_[p.index] + p.local.x + half_along,
              p.local.y - half_lateral,
              p.local.y + half_lateral,
              std::cos(relative) < 0.0};
    if (actor_speed > 0.3) {
      // A moving cyclist goes on while the ego passes: stay out until past where it will be.
      const double closing = std::max(params_.bypass_speed - actor_speed, 1.0);
      b.s_last += actor_speed * (b.s_last - s_ego + ego.length + params_.bypass_ramp) / closing;
    }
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
  double s_last = 0.0;
  double offset = 0.0;
  std::vector<size_t> cluster;
  const auto plan_side = [&](bool left) {
    s_last = blockers[0].s_last;
    double edge = left ? blockers[0].high : blockers[0].low;
    cluster.assign(1, blockers[0].actor);
    for (size_t k = 1; k < blockers.size(); ++k) {
      if (blockers[k].s_first - s_last > 12.0) break;
      s_last = std::max(s_last, blockers[k].s_last);
      edge = left ? std::max(edge, blockers[k].high) : std::min(edge, blockers[k].low);
      cluster.push_back(blockers[k].actor);
    }
    offset = left ? edge + ego_half_width + params_.bypass_margin
                  : edge - ego_half_width - params_.bypass_margin;
    return std::abs(offset) <= 4.5;  // more than a lane: not a pass we can make
  };
  // An oncoming car that stopped over the centre line is passed on the right, away from its
  // lane, unless it stands right of the route's centre.
  const double centre = (blockers[0].low + blockers[0].high) / 2.0;
  const bool pass_left = centre < (blockers[0].against ? 0.0 : kPassRightCentre);
  if (!plan_side(pass_left) && !plan_side(!pass_left)) return;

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
    passing_.clear();
    bypass_cluster_.clear();
    for (const size_t a : cluster) bypass_cluster_.push_back(actors[a].id);
    bypass_rear_ = s_first;
    for (const size_t a : cluster) {
      if (Norm(actors[a].velocity) > 0.3) passing_.push_back(actors[a].id);
    }
  } else {
    waiting_for_gap_ = true;
    wait_index_ = profile.full_start;
  }
}

double ExpertPlanner::PullOutSpeed(const LateralProfile& profile, bool passing_movers) const {
  if (passing_movers) return kPullOutSpeed;
  // The lateral acceleration of a shift grows with (speed / ramp length)^2.
  const double ramp = arc_[profile.full_start] - arc_[profile.ramp_in_start];
  return std::clamp(kPullOutSpeed * ramp / kPullOutRamp, kPullOutSpeed, kPullOutMax);
}

bool ExpertPlanner::BypassIsClear(const Observation& observation, const LateralProfile& profile,
                                  const std::vector<size_t>& cluster) const {
  const DenseRoute& route = *observation.dense_route;
  const EgoState& ego = observation.ego;
  const size_t start = follower_.index();
  const double s_ego = arc_[start];
  const double s_exit = arc_[profile.full_end];
  const auto& actors = *observation.actors;
  const bool passing_movers = std::any_of(cluster.begin(), cluster.end(),
                                          [&](size_t c) { return Norm(actors[c].velocity) > 0.3; });
  // Time to reach the exit accelerating at kPassAcceleration: up to the pull-out speed until
  // the full shift (Step's cap), then up to the bypass speed.
  const double accel = passing_movers ? kMoverPassAcceleration : kPassAcceleration;
  const double v0 = std::max(ego.forward_speed(), 0.0);
  const double v_max = std::max(params_.bypass_speed, v0);
  const double pull_out = std::max(0.0, std::min(arc_[profile.full_start], s_exit) - s_ego);
  const double v_pull = std::max(PullOutSpeed(profile, passing_movers), v0);
  const double t_pull = TravelTime(pull_out, v0, accel, v_pull);
  const double v_full = std::min(v_pull, std::sqrt(v0 * v0 + 2.0 * accel * pull_out));
  const double t_exit = t_pull + TravelTime(s_exit - s_ego - pull_out, v_full, accel, v_max);
  const size_t first = start > 40 ? start - 40 : 0;
  const size_t last = IndexAt(arc_, s_exit + 150.0) + 1;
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
      // Passing a moving cyclist takes longer than modelled and may be stretched: only with
      // no oncoming car in sight.
      if (passing_movers) return false;
      if (s_actor + along * (t_exit + 1.5) >= s_exit + 10.0) continue;
      // It would meet the ego before the exit: a scenario car brakes for the ego in its lane
      // (background cars are not relied on); enough if it stops beyond where the ego is back in.
      if (actor.background || actor.kind != ActorKind::kVehicle) return false;
      const double ego_front = s_ego + ego.length / 2.0;
      // Past the obstacles it steers back in over kBackInRamp (BackInBeforeOncoming), its side
      // in the car's way the whole way, its centre in the car's lane only while shifted more
      // than `in_lane`: a shift too small for that is not braked for at all.
      const double in_lane = std::abs(lateral) - kOncomingLaneHalf;
      if (std::abs(profile.offset) <= in_lane + 0.1) return false;
      const double back_in = s_exit - 1.0 + kBackInClear + kBackInRamp;
      const double centre_out =
          back_in - kBackInRamp * std::max(in_lane, 0.0) / std::abs(profile.offset);
      if (!OncomingStopsBeyond(ego_front, v0, v_pull, arc_[profile.full_start] + ego.length / 2.0,
                               v_max, centre_out, back_in, s_actor - actor.length / 2.0, -along)) {
        return false;
      }
    } else if (along <= 0.5) {
      // Standing: in the way unless it stands beyond where the ego is back in its lane (as
      // an oncoming car that stopped for the ego does).
      const double clear = s_exit + params_.bypass_ramp / 2.0 + ego.length / 2.0;
      if (s_actor > s_ego - 5.0 && s_actor < s_exit + 10.0 &&
          s_actor - actor.length / 2.0 < clear + kOncomingStopRoom) {
        return false;
      }
    } else {
      if (s_actor < s_ego + 5.0 && s_actor > s_ego - 40.0 && along > v0 + 1.0) return false;
      // Slower and ahead: only if the ego would catch it up before it is back in its lane.
      if (s_actor >= s_ego && s_actor + along * t_exit < s_exit + 10.0 && along < v_max) {
        return false;
      }
    }
  }
  return true;
}

void ExpertPlanner::KeepBypassPastMovers(const Observation& observation) {
  if (bypass_.offset < 0.0 && bypass_cluster_.empty() && passing_.empty() && emergency_.is_null() &&
      observation.actors != nullptr) {
    KeepRightOfInvaders(observation, arc_, follower_.index(), params_, true, &bypass_);
    return;
  }
  if (bypass_.offset != 0.0 && passing_.empty() && emergency_.is_null() &&
      !bypass_cluster_.empty() && observation.actors != nullptr) {
    // Not yet beside the obstacles and the gap closed (a car came into view, or one stopped in
    // the lane the pass uses): back into the lane behind them and wait for the next gap,
    // rather than end up facing it in its lane.
    const double s_front = arc_[follower_.index()] + observation.ego.length / 2.0;
    if (s_front < bypass_rear_ - kAbortBeforeObstacle) {
      std::vector<size_t> cluster;
      const auto& actors = *observation.actors;
      for (size_t a = 0; a < actors.size(); ++a) {
        if (std::find(bypass_cluster_.begin(), bypass_cluster_.end(), actors[a].id) !=
            bypass_cluster_.end()) {
          cluster.push_back(a);
        }
      }
      if (!BypassIsClear(observation, bypass_, cluster)) {
        bypass_ = LateralProfile{};
        bypass_cluster_.clear();
      }
    } else {
      BackInBeforeOncoming(observation, arc_, follower_.index(), &bypass_);
    }
    return;
  }
  if (bypass_.offset == 0.0 || passing_.empty() || observation.actors == nullptr) return;
  const DenseRoute& route = *observation.dense_route;
  const size_t start = follower_.index();
  const double s_ego = arc_[start];
  const size_t last = IndexAt(arc_, s_ego + 60.0) + 1;
  double s_needed = -1e9;
  double s_rear = 1e9;  // m of arc of the nearest passed cyclist's rear
  std::vector<size_t> cluster;
  const auto& actors = *observation.actors;
  for (size_t a = 0; a < actors.size(); ++a) {
    const ActorView& actor = actors[a];
    if (std::find(passing_.begin(), passing_.end(), actor.id) == passing_.end()) continue;
    cluster.push_back(a);
    const size_t first = start > 30 ? start - 30 : 0;
    const RouteProjection p = Project(route, first, last, actor.pose.position);
    if (!p.found) continue;
    s_rear = std::min(s_rear, arc_[p.index] + p.local.x - actor.length / 2.0);
    // Back in only with the ego's rear a car length ahead of the cyclist's front.
    s_needed = std::max(
        s_needed, arc_[p.index] + p.local.x + actor.length / 2.0 + observation.ego.length * 1.5);
  }
  if (s_needed < -1e8) return;
  // Not yet alongside and the pass no longer clear (oncoming traffic came into view): back in.
  if (s_ego + observation.ego.length / 2.0 < s_rear - kAbortRoom &&
      !BypassIsClear(observation, bypass_, cluster)) {
    bypass_ = LateralProfile{};
    passing_.clear();
    return;
  }
  const size_t needed = IndexAt(arc_, s_needed);
  if (needed > bypass_.full_end) {
    const double ramp = arc_[bypass_.ramp_out_end] - arc_[bypass_.full_end];
    bypass_.full_end = needed;
    bypass_.ramp_out_end = IndexAt(arc_, arc_[needed] + ramp);
  }
}

}  // namespace loopbench::agents
