// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// The expert's giving way: stop signs, and actors whose predicted path crosses the ego's
// (crossing and oncoming traffic at junctions, flows merged into, red-light runners).
#include <algorithm>
#include <cmath>
#include <numbers>

#include "expert_gap.h"
#include "expert_geometry.h"
#include "expert_planner.h"

namespace loopbench::agents {

using expert::IndexAt;

namespace {

constexpr double kPredictionStep = 0.1;      // s between predicted poses
constexpr double kMovingSpeed = 0.5;         // m/s: slower actors are taken as standing
constexpr double kYieldBraking = 6.0;        // m/s^2: harder than this, the ego goes on
constexpr double kLateralMargin = 0.3;       // m kept all round a predicted footprint
constexpr double kStopBeforeConflict = 1.0;  // m between the ego's bumper and the conflict
constexpr double kHysteresis = 0.2;          // s less margin once the ego has gone
constexpr double kPatience = 5.0;            // s standing before gaps are taken tighter
constexpr double kMarginDecay = 0.1;         // s of margin dropped per s waited beyond that
constexpr double kMinMargin = 0.3;           // s: the tightest gap margin ever accepted
constexpr double kMinCommittedMargin = 0.2;  // s: the tightest kept once gone
constexpr double kOcclusionRange = 40.0;     // m ahead where occluders and junctions count
constexpr double kLargeLength = 5.0;         // m: vehicles this long block the view
constexpr double kOcclusionBraking = 3.5;    // m/s^2 the speed cap plans to stop with
constexpr double kCreepSpeed = 3.0;          // m/s: the cap never goes below this
constexpr double kOffLane = 1.5;             // m from the route lane: the ego is pulling out
constexpr double kMergeLookBehind = 40.0;    // m behind the ego where closing cars count
constexpr double kMergeTime = 4.0;           // s a closing car must be away to pull out before it
constexpr double kRunUp = 9.0;               // m back from a fast stream's path to wait
constexpr double kRunUpSpeed = 5.0;          // m/s: a stream this fast is waited for with a run-up
constexpr double kGoUncertainty = 0.5;       // m/s^2 less than commanded a drive-off may give
constexpr double kAmpleClearance = 0.2;      // s over the margin: a drive-off leaving this is taken
constexpr double kCommitRange = 15.0;        // m ahead where a crossing makes the ego commit
constexpr double kSpeedWindow = 30.0;        // m ahead whose curves and limits cap the speed (Step)
constexpr double kChord = 6.0;               // m of route the curvature is measured over
constexpr double kCurveLateralAcceleration = 2.5;  // m/s^2 in curves (Step's curve speed)
constexpr double kStandstill = 1.0;       // m/s: slower, a gap taken is a drive-off from the line
constexpr double kHoldHorizon = 3.0;      // s: standing in a path, hold for actors this close
constexpr double kOncomingAngle = 2.6;    // rad: heading this far from the route's is oncoming
constexpr double kOncomingLateral = 4.0;  // m from the route: on the ego's road
constexpr double kMaxPredictedTurn = std::numbers::pi / 2.0;  // rad over the prediction
constexpr double kSameWay = 0.5;      // rad: a path ending this close to the route's heading joins
constexpr double kJoinLength = 10.0;  // m of route a joining path must run along
// A car going the ego's way in the next lane, where the ego turns off at a junction ahead: a
// SUMO car going straight may change into the ego's lane at the junction's entry (in one tick,
// as seen on town01_grid), into the ego's rear still in that lane; the ego gets out briskly.
constexpr double kNextLaneMin = 2.0;     // m from the route: beside the ego's lane, not in it
constexpr double kNextLaneMax = 5.0;     // m from the route: the next lane, no farther
constexpr double kTurnOff = 0.6;         // rad from the car's heading: the route has left its way
constexpr double kTurnLookahead = 25.0;  // m ahead where such a turn counts
constexpr double kCutMargin = 1.0;       // m kept between the car's front and the ego's rear
constexpr double kSameSource = 4.0;      // m: cars appearing this close come from one source
constexpr double kStreamPause = 1.0;     // s past the longest headway seen: the stream has ended

/// Whether a car in the next lane, at route arc `s_actor` m (its centre projected on the
/// route), would reach the ego's rear before the ego, driving off as `go` says, has turned out
/// of the lane the car may change into: the place where the route turns off kTurnOff from the
/// car's heading, inside a junction, plus half the ego's length.
bool CutsIntoTurn(const std::vector<RoutePoint>& points, const std::vector<double>& arc,
                  double s_ego, double ego_half_length, double heading, double speed,
                  double acceleration, double s_actor, double actor_length,
                  const expert::GoProfile& go) {
  if (s_actor > s_ego + ego_half_length) return false;  // ahead of the ego: not from behind
  double s_leave = -1.0;
  for (size_t i = IndexAt(arc, s_ego); i < points.size() && arc[i] < s_ego + kTurnLookahead; ++i) {
    if (points[i].in_junction && std::abs(WrapAngle(points[i].pose.heading - heading)) > kTurnOff) {
      s_leave = arc[i] + ego_half_length;
      break;
    }
  }
  if (s_leave < 0.0) return false;
  const double a = std::max(acceleration, 0.0);
  for (double t = 0.0; t <= kHoldHorizon + 1e-9; t += kPredictionStep) {
    const double s_centre = go.At(t);
    if (s_centre >= s_leave) return false;  // out of the lane first
    const double front = s_actor + actor_length / 2.0 + speed * t + 0.5 * a * t * t;
    if (front + kCutMargin >= s_centre - ego_half_length) return true;
  }
  return false;
}

}  // namespace

double ExpertPlanner::EgoArc(const Observation& observation) const {
  const auto& points = observation.dense_route->points;
  const size_t start = follower_.index();
  return arc_[start] - observation.ego.pose.ToLocal(points[start].pose.position).x;
}

ExpertPlanner::Leader ExpertPlanner::MergeLeader(const Observation& observation) const {
  const DenseRoute& route = *observation.dense_route;
  const auto& points = route.points;
  const EgoState& ego = observation.ego;
  const size_t start = follower_.index();
  if (points.empty() || ego.forward_speed() > 2.0) return {};
  const double ego_lateral = points[start].pose.ToLocal(ego.pose.position).y - bypass_.At(start);
  if (std::abs(ego_lateral) < kOffLane) return {};
  const double s_ego = EgoArc(observation);
  const size_t first = start > 100 ? start - 100 : 0;
  const size_t last = IndexAt(arc_, s_ego + ego.length + 10.0) + 1;
  for (const ActorView& actor : *observation.actors) {
    if (actor.kind == ActorKind::kPedestrian) continue;
    const expert::RouteProjection p = expert::Project(route, first, last, actor.pose.position);
    if (!p.found || std::abs(p.local.y - bypass_.At(p.index)) > 2.0) continue;
    const double s = arc_[p.index] + p.local.x;
    const double along = Dot(actor.velocity, points[p.index].pose.Forward());
    const double beside = (actor.length + ego.length) / 2.0 + 2.0;
    const bool alongside = std::abs(s - s_ego) < beside;
    const bool closing = s < s_ego && s > s_ego - kMergeLookBehind && along > 0.5 &&
                         (s_ego - s - beside) / along < kMergeTime;
    if (alongside || closing) return {0.0, 0.0};
  }
  return {};
}

void ExpertPlanner::NoteAppearance(const ActorView& actor, double time, Track& track) {
  track.first_seen = time;
  if (actor.background || actor.kind != ActorKind::kVehicle ||
      actor.subtype == ActorSubtype::kBicycle) {
    return;
  }
  for (size_t i = 0; i < streams_.size(); ++i) {
    expert::Stream& stream = streams_[i];
    if (Distance(stream.source, actor.pose.position) > kSameSource) continue;
    const double headway = time - stream.newest_time;
    stream.min_headway = std::min(stream.min_headway, headway);
    stream.max_headway = std::max(stream.max_headway, headway);
    stream.newest_time = time;
    ++stream.cars;
    track.stream = static_cast<int>(i);
    return;
  }
  expert::Stream stream;
  stream.source = actor.pose.position;
  stream.newest_time = time;
  streams_.push_back(std::move(stream));
  track.stream = static_cast<int>(streams_.size() - 1);
}

void ExpertPlanner::UpdateTracks(const Observation& observation) {
  if (observation.actors == nullptr) return;
  // Actors there at the first look did not appear in view: they start no stream.
  const bool first_look = tracks_.empty() && observation.time < 0.5;
  std::map<ActorId, Track> next;
  for (const ActorView& actor : *observation.actors) {
    Track track;
    track.speed = Norm(actor.velocity);
    track.heading = track.speed > kMovingSpeed ? std::atan2(actor.velocity.y, actor.velocity.x)
                                               : actor.pose.heading;
    track.time = observation.time;
    const auto it = tracks_.find(actor.id);
    if (it != tracks_.end()) {
      const Track& last = it->second;
      const double dt = observation.time - last.time;
      if (dt > 1e-3) {
        // Heading from velocity is noisy at walking pace: estimate turns only when moving.
        const double yaw_rate = track.speed > 2.0 && last.speed > 2.0
                                    ? WrapAngle(track.heading - last.heading) / dt
                                    : 0.0;
        const double acceleration = (track.speed - last.speed) / dt;
        track.yaw_rate = 0.6 * last.yaw_rate + 0.4 * std::clamp(yaw_rate, -1.0, 1.0);
        track.acceleration = 0.6 * last.acceleration + 0.4 * std::clamp(acceleration, -10.0, 5.0);
      } else {
        track.yaw_rate = last.yaw_rate;
        track.acceleration = last.acceleration;
      }
      track.first_seen = last.first_seen;
      track.stream = last.stream;
    } else if (!first_look) {
      NoteAppearance(actor, observation.time, track);
    } else {
      track.first_seen = observation.time;
    }
    next.emplace(actor.id, track);
  }
  tracks_ = std::move(next);
}

ExpertPlanner::Leader ExpertPlanner::StopSignLeader(const Observation& observation) {
  Leader leader;
  pending_stop_arc_ = 1e18;
  if (observation.stop_signs == nullptr || observation.stop_signs->empty()) return leader;
  const auto& points = observation.dense_route->points;
  const EgoState& ego = observation.ego;
  const double s_ego = EgoArc(observation);
  const size_t first = follower_.index() > 10 ? follower_.index() - 10 : 0;
  const size_t last = IndexAt(arc_, s_ego + params_.horizon) + 1;
  for (const StopSign& sign : *observation.stop_signs) {
    if (std::find(stops_done_.begin(), stops_done_.end(), sign.id) != stops_done_.end()) continue;
    if (Distance(sign.centre, ego.pose.position) > params_.horizon + 10.0) continue;
    // The route point nearest the trigger volume's centre, if the route runs through it.
    size_t best = last;
    double best_distance = 1e18;
    for (size_t i = first; i < last && i < points.size(); ++i) {
      const Vec2 d = points[i].pose.position - sign.centre;
      if (std::abs(d.x) > sign.extent.x + 1.0 || std::abs(d.y) > sign.extent.y + 1.0) continue;
      const double distance = Norm(d);
      if (distance < best_distance) {
        best_distance = distance;
        best = i;
      }
    }
    if (best >= last || best >= points.size()) continue;
    // m from the ego's centre to where its centre should stand: the volume's centre, where
    // RunningStopTest surely sees the ego.
    const double to_stop = arc_[best] - s_ego;
    if (to_stop < -3.0) {
      stops_done_.push_back(sign.id);  // passed without stopping: nothing left to do
      continue;
    }
    if (std::abs(to_stop) < 3.0 && standing_since_ >= 0.0 &&
        observation.time - standing_since_ >= params_.stop_sign_hold) {
      stops_done_.push_back(sign.id);
      continue;
    }
    // IDM stands min_gap behind its leader: put the virtual one that far past the stop point.
    // Once at the stop point, stand (rather than creep the last half metre).
    pending_stop_arc_ = std::min(pending_stop_arc_, arc_[best]);
    const double gap = to_stop < 1.5 ? 0.5 * params_.min_gap : to_stop - 0.5 + params_.min_gap;
    if (gap < leader.gap) leader = {gap, 0.0};
  }
  return leader;
}

ExpertPlanner::Leader ExpertPlanner::ConflictLeader(const Observation& observation,
                                                    double held_speed) {
  Leader leader;
  if (observation.actors == nullptr) return leader;
  const DenseRoute& route = *observation.dense_route;
  const auto& points = route.points;
  const EgoState& ego = observation.ego;
  const double speed = std::max(ego.forward_speed(), 0.0);
  const double s_ego = EgoArc(observation);
  const double ego_half_length = ego.length / 2.0;
  const double ego_half_width = ego.width / 2.0;
  // A commitment ends past the paths crossed, or when something else has stopped the ego.
  const bool stopped = standing_since_ >= 0.0 && observation.time - standing_since_ > 0.5;
  if (gap_.committed && (s_ego > gap_.until_arc || stopped)) gap_ = {};
  gap_.clearing = false;
  // Held up long at the same place: accept tighter (still collision-free) gaps, as a driver
  // who would otherwise never get through does.
  const double waited = standing_since_ >= 0.0 ? observation.time - standing_since_ : 0.0;
  double margin = std::max(
      kMinMargin, params_.conflict_margin - std::max(waited - kPatience, 0.0) * kMarginDecay);
  const bool was_committed = gap_.committed;
  // Once gone, only a clearly worse conflict than the gap it took stops the ego (no
  // go-stop-go flicker), though moving resets its patience.
  if (gap_.committed) {
    margin = std::max(kMinCommittedMargin, std::min(margin, gap_.margin) - kHysteresis);
  }
  const size_t first = IndexAt(arc_, s_ego - 1.0);
  const size_t behind = IndexAt(arc_, s_ego - 30.0);
  const size_t end = IndexAt(arc_, s_ego + params_.conflict_lookahead) + 1;
  // The speed the ego will want at each place ahead: the route's speed limits and curves
  // (curvature over chords, as a polyline's kinks overstate it) within kSpeedWindow m, or
  // whatever lower cap holds it now.
  const size_t last = std::min(IndexAt(arc_, arc_[end - 1] + kSpeedWindow) + 1, points.size());
  // A gap taken from the line is driven through with brisk curves (Step does so too).
  const bool brisk = speed < kStandstill || (gap_.committed && gap_.brisk_curves);
  const double lateral_acceleration =
      brisk ? expert::kBriskCurveLateralAcceleration : kCurveLateralAcceleration;
  std::vector<double> point_speed(last - first, 0.0);
  std::vector<double> curve_speed(last - first, 1e9);
  for (size_t i = first; i < last; ++i) {
    size_t j = i;
    while (j + 1 < points.size() && arc_[j] - arc_[i] < kChord) ++j;
    const double span = arc_[j] - arc_[i];
    const double curvature =
        span > 1.0 ? std::abs(WrapAngle(points[j].pose.heading - points[i].pose.heading)) / span
                   : 0.0;
    curve_speed[i - first] = curvature > 1e-4 ? std::sqrt(lateral_acceleration / curvature) : 1e9;
    point_speed[i - first] = std::min(points[i].speed_limit, curve_speed[i - first]);
  }
  const auto route_cap = [&](double s) {
    double cap = 1e9;
    for (size_t i = IndexAt(arc_, s); i < last && arc_[i] <= s + kSpeedWindow; ++i) {
      if (i >= first) cap = std::min(cap, point_speed[i - first]);
    }
    return cap;
  };
  const auto curve_cap = [&](double s) {
    double cap = 1e9;
    for (size_t i = IndexAt(arc_, s); i < last && arc_[i] <= s + kSpeedWindow; ++i) {
      if (i >= first) cap = std::min(cap, curve_speed[i - first]);
    }
    return cap;
  };
  const double other_cap = held_speed;
  const expert::GoProfile go =
      expert::DriveOff(s_ego, speed, params_.conflict_horizon + 2.0,
                       [&](double s) { return std::max(std::min(route_cap(s), other_cap), 1.0); });
  const int steps = static_cast<int>(std::ceil(params_.conflict_horizon / kPredictionStep));
  bool any_crossing = false;  // some actor's path meets the ego's ahead
  double zone_end = s_ego;    // m of arc where the last such meeting place ends
  // A moving actor whose predicted footprint covers the ego's path ahead.
  struct Crossing {
    std::vector<expert::PathOccupancy> occupancies;
    double s_min{1e18};   // m of arc: the first place where the ego would overlap it
    double s_max{-1e18};  // m of arc: the last such place
    double speed{0.0};    // m/s
    bool oncoming{false};
    bool joins{false};   // its path joins the route going the ego's way
    bool stream{false};  // a fast scenario car (a flow's): waited for with a run-up
    ActorId id;
  };
  std::vector<Crossing> crossings;

  for (const ActorView& actor : *observation.actors) {
    if (actor.kind == ActorKind::kStatic) continue;
    const auto track_it = tracks_.find(actor.id);
    if (track_it == tracks_.end()) continue;
    const Track& track = track_it->second;
    if (track.speed < kMovingSpeed) continue;
    if (IsMergePartner(actor.id)) continue;  // joins the ego's lane: expert_merge.cc
    const double reach_out = track.speed * params_.conflict_horizon + 10.0;
    if (Distance(actor.pose.position, ego.pose.position) > params_.conflict_lookahead + reach_out) {
      continue;
    }
    // Already in the ego's lane and going its way: a leader or a follower, which the gap
    // keeping handles.
    bool oncoming = false;
    {
      const expert::RouteProjection p = expert::Project(route, behind, end, actor.pose.position);
      const double relative = std::abs(WrapAngle(track.heading - points[p.index].pose.heading));
      if (p.found && std::abs(p.local.y) < 1.6 && relative < 0.5) continue;
      // Oncoming on the ego's road outside junctions (even over the centre line, as in
      // InvadingTurn): standing still in its way is no way to let it pass.
      oncoming = p.found && !points[p.index].in_junction &&
                 std::abs(p.local.y) < kOncomingLateral && relative > kOncomingAngle;
      if (speed >= 0.5 && p.found && actor.background && relative < kSameWay &&
          std::abs(p.local.y) > kNextLaneMin && std::abs(p.local.y) < kNextLaneMax &&
          CutsIntoTurn(points, arc_, s_ego, ego_half_length, track.heading, track.speed,
                       track.acceleration, arc_[p.index] + p.local.x, actor.length, go)) {
        gap_.clearing = true;
      }
    }
    // Passing obstacles in its lane: the pass's own gap check counts on an oncoming scenario
    // car braking for the ego (expert_bypass.cc); yielding to it here would strand the ego.
    if (oncoming && !actor.background && bypass_.offset != 0.0 && !bypass_cluster_.empty()) {
      continue;
    }
    // Predict: constant turn rate (capped), braking continued to a stop, no speeding up.
    double x = actor.pose.position.x;
    double y = actor.pose.position.y;
    double heading = track.heading;
    double v = track.speed;
    const double braking = std::min(track.acceleration, 0.0);
    double turned = 0.0;
    // Coarse reach for a quick rejection before the exact box test.
    const double reach = (actor.length + actor.width + ego.length + ego.width) / 2.0 + 1.0;
    Crossing crossing;
    crossing.id = actor.id;
    crossing.stream = !actor.background && actor.kind == ActorKind::kVehicle &&
                      actor.subtype != ActorSubtype::kBicycle && track.speed >= kRunUpSpeed;
    crossing.oncoming = oncoming;
    crossing.speed = track.speed;
    auto& occupancies = crossing.occupancies;
    double& s_min = crossing.s_min;
    double& s_max = crossing.s_max;
    for (int k = 0; k <= steps; ++k) {
      const double t = k * kPredictionStep;
      if (k > 0) {
        const double turn = std::clamp(track.yaw_rate * kPredictionStep,
                                       -kMaxPredictedTurn - turned, kMaxPredictedTurn - turned);
        turned += turn;
        heading += turn;
        const double v_next = std::max(v + braking * kPredictionStep, 0.0);
        const double step = 0.5 * (v + v_next) * kPredictionStep;
        v = v_next;
        x += std::cos(heading) * step;
        y += std::sin(heading) * step;
      }
      const expert::Box body{{x, y},
                             UnitVector(heading),
                             actor.length / 2.0 + kLateralMargin,
                             actor.width / 2.0 + kLateralMargin};
      expert::PathOccupancy o{t, 1e18, -1e18};
      for (size_t i = first; i < end && i < points.size(); ++i) {
        const Vec2 p = bypass_.Shifted(route, i);
        if (std::abs(p.x - x) + std::abs(p.y - y) > reach) continue;
        const expert::Box ego_there{p, UnitVector(points[i].pose.heading), ego_half_length,
                                    ego_half_width};
        if (expert::Overlap(body, ego_there)) {
          o.low = std::min(o.low, arc_[i]);
          o.high = std::max(o.high, arc_[i]);
        }
      }
      if (o.high >= o.low) {
        occupancies.push_back(o);
        s_min = std::min(s_min, o.low);
        s_max = std::max(s_max, o.high);
      }
      if (v <= 0.0) {
        // Stops in (or short of) the ego's path: it stays there for the rest of the horizon.
        for (double later = t + kPredictionStep;
             later <= params_.conflict_horizon && o.high >= o.low; later += kPredictionStep) {
          occupancies.push_back({later, o.low, o.high});
        }
        break;
      }
    }
    if (track.stream >= 0 && crossing.stream) {
      expert::LearnStream(streams_[static_cast<size_t>(track.stream)],
                          observation.time - track.first_seen, occupancies);
    }
    if (occupancies.empty()) continue;
    if (s_max < s_ego) continue;  // only behind the ego: gone by
    // A path met close ahead: how the ego drives off now matters.
    if (s_min - s_ego < kCommitRange) {
      any_crossing = true;
      zone_end = std::max(zone_end, s_max);
    }
    crossing.joins =
        !oncoming && s_max - s_min > kJoinLength &&
        std::abs(WrapAngle(heading - points[IndexAt(arc_, s_max)].pose.heading)) < kSameWay;
    if (track.stream >= 0 && crossing.stream) {
      expert::Stream& stream = streams_[static_cast<size_t>(track.stream)];
      stream.speed = crossing.speed;
      stream.joins = crossing.joins;
      stream.oncoming = crossing.oncoming;
    }
    crossings.push_back(std::move(crossing));
  }
  // The cars of a stream not yet there, no sooner than its shortest headway after the last.
  for (const expert::Stream& stream : streams_) {
    Crossing phantom;
    phantom.occupancies =
        expert::StreamOccupancies(stream, observation.time, params_.conflict_horizon, kStreamPause);
    if (phantom.occupancies.empty()) continue;
    for (const expert::PathOccupancy& o : phantom.occupancies) {
      phantom.s_min = std::min(phantom.s_min, o.low);
      phantom.s_max = std::max(phantom.s_max, o.high);
    }
    if (phantom.s_max < s_ego) continue;
    phantom.speed = stream.speed;
    phantom.oncoming = stream.oncoming;
    phantom.joins = stream.joins;
    phantom.stream = true;
    if (phantom.s_min - s_ego < kCommitRange) {
      any_crossing = true;
      zone_end = std::max(zone_end, phantom.s_max);
    }
    crossings.push_back(std::move(phantom));
  }

  // A path that joins the route going its way (a flow the ego turns into): past the join the
  // ego keeps ahead of it at its speed, above the limit if need be (expert_merge.cc's follower
  // keeping does so), rather than be caught up at the route's speed: else no gap in a flow
  // faster than the limit is ever taken.
  double keep = 0.0;     // m/s
  double s_join = 1e18;  // m of arc
  for (const Crossing& c : crossings) {
    if (c.joins && c.speed > route_cap(c.s_min) + 0.5) {
      keep = std::max(keep, c.speed + 0.5);
      s_join = std::min(s_join, c.s_min);
    }
  }
  const auto go_cap = [&](double s) {
    const double cap = std::min(route_cap(s), other_cap);
    return std::max(s < s_join ? cap : std::max(cap, std::min(keep, curve_cap(s))), 1.0);
  };
  // Weigh drive-offs from brisk to gentle: the briskest that leaves ample room, else the one
  // that leaves the most. Each is also planned a little slower than commanded (the throttle
  // fades with speed): the ego's real course lies between, and both must clear.
  const double duration = params_.conflict_horizon + 2.0;
  // With nothing crossing the path there is nothing to weigh: the brisk drive-off clears.
  double best_clearance = 1e9;
  double best_acceleration = expert::kGoAcceleration;
  // The chosen drive-off as commanded and planned slower: the per-actor waits check both, as
  // the weighing does (a gap the slower course clears can still be entered too early).
  expert::GoProfile best;
  expert::GoProfile best_fast;
  if (!crossings.empty()) best_clearance = -1.0;
  for (const double a : expert::kGoAccelerations) {
    if (crossings.empty()) break;
    expert::GoProfile fast = expert::DriveOff(s_ego, speed, duration, go_cap, a);
    expert::GoProfile slow = expert::DriveOff(s_ego, speed, duration, go_cap, a - kGoUncertainty);
    double clearance = 1e9;
    for (const Crossing& c : crossings) {
      clearance = std::min({clearance, expert::TimeClearance(c.occupancies, fast),
                            expert::TimeClearance(c.occupancies, slow)});
    }
    if (clearance > best_clearance + 1e-6) {
      best_clearance = clearance;
      best_acceleration = a;
      best = std::move(slow);
      best_fast = std::move(fast);
    }
    if (clearance >= margin + kAmpleClearance) break;
  }

  for (const Crossing& c : crossings) {
    if (best_clearance >= margin) break;  // driving off now clears every actor with the margin
    const auto& occupancies = c.occupancies;
    const double t_slow = expert::FirstConflict(occupancies, best, margin);
    const double t_fast = expert::FirstConflict(occupancies, best_fast, margin);
    const double t_conflict = t_slow < 0.0   ? t_fast
                              : t_fast < 0.0 ? t_slow
                                             : std::min(t_slow, t_fast);
    if (t_conflict < 0.0) continue;          // this one is cleared
    const double d_front = c.s_min - s_ego;  // m the ego can go before it touches the path
    if (d_front <= 0.0) {
      // Part of the ego is in this actor's path already. Standing, it holds unless the
      // actor would reach it there before (or without) it driving off into the actor.
      double t_spot = -1.0;  // s when the actor covers where the ego stands
      for (const expert::PathOccupancy& o : occupancies) {
        if (o.low <= s_ego && s_ego <= o.high) {
          t_spot = o.time;
          break;
        }
      }
      if (!c.oncoming && speed < 0.5 && t_conflict < kHoldHorizon &&
          (t_spot < 0.0 || t_spot > t_conflict)) {
        leader = {0.0, 0.0};
      }
      if (speed >= 0.5 && t_conflict < kHoldHorizon) gap_.clearing = true;
      continue;
    }
    // A fast stream is waited for back from its path: driving off from there, the ego meets
    // the path at speed and crosses it in a gap a standing start would not fit. Already
    // closer, it stops where it comfortably can (standing, where it stands).
    // The run-up never keeps the ego short of a stop sign it has still to stop at, which it
    // would then stop at again after driving off.
    double run_up = c.stream ? kRunUp : kStopBeforeConflict;
    if (pending_stop_arc_ < c.s_min) {
      run_up = std::clamp(c.s_min - pending_stop_arc_, kStopBeforeConflict, run_up);
    }
    // Nor does it stand in another actor's path (a near lane crossed before a far one).
    for (const Crossing& other : crossings) {
      const double wait = c.s_min - run_up;
      if (&other != &c && wait > other.s_min - kStopBeforeConflict && wait < other.s_max) {
        run_up = std::max(c.s_min - other.s_min + kStopBeforeConflict, kStopBeforeConflict);
      }
    }
    const double room =
        std::max(d_front - run_up, std::min(speed * speed / (2.0 * params_.comfortable_braking),
                                            d_front - kStopBeforeConflict));
    const double stopping = speed * speed / (2.0 * kYieldBraking);
    const bool ego_first = go.At(occupancies.front().time) > c.s_min;
    if (d_front < stopping && (gap_.committed || ego_first)) {
      continue;  // too late to stop before it: go on through rather than stop in its path
    }
    const double gap = std::max(room, 0.0) + params_.min_gap;
    if (gap < leader.gap) leader = {gap, 0.0};
  }
  if (leader.gap < 1e8) {
    gap_ = {};
  } else if (gap_.clearing || any_crossing) {
    // The gap is taken: drive off as weighed until the ego is clear of the paths it crosses.
    gap_.committed = true;
    gap_.until_arc = std::max(gap_.until_arc, zone_end);
    gap_.acceleration = gap_.clearing ? expert::kGoAcceleration : best_acceleration;
    if (!was_committed) {
      gap_.margin = margin;
      gap_.brisk_curves = speed < kStandstill;
    }
    gap_.keep_speed = std::max(gap_.keep_speed, keep);
    gap_partners_.clear();
    for (const Crossing& c : crossings) gap_partners_.push_back(c.id);
  }
  return leader;
}

double ExpertPlanner::OcclusionSpeedCap(const Observation& observation) const {
  if (observation.actors == nullptr) return 1e9;
  const DenseRoute& route = *observation.dense_route;
  const auto& points = route.points;
  const EgoState& ego = observation.ego;
  const size_t start = follower_.index();
  const double s_ego = EgoArc(observation);
  // The next junction: where crossing traffic may come from behind an occluder.
  const size_t end = IndexAt(arc_, s_ego + kOcclusionRange) + 1;
  double to_junction = -1.0;
  for (size_t i = start; i < end && i < points.size(); ++i) {
    if (points[i].in_junction) {
      to_junction = arc_[i] - s_ego - ego.length / 2.0;
      break;
    }
  }
  if (points[start].in_junction) to_junction = 0.0;
  if (to_junction < 0.0) return 1e9;
  bool occluded = false;
  for (const ActorView& actor : *observation.actors) {
    const bool large = actor.subtype == ActorSubtype::kTruck ||
                       actor.subtype == ActorSubtype::kBus || actor.length >= kLargeLength;
    // Standing (or crawling) large vehicles screen the view; moving ones pass on.
    if (!large || actor.kind == ActorKind::kPedestrian || Norm(actor.velocity) > 2.0) continue;
    if (Distance(actor.pose.position, ego.pose.position) > kOcclusionRange) continue;
    const expert::RouteProjection p = expert::Project(route, start, end, actor.pose.position);
    if (!p.found) continue;
    const double lateral = std::abs(p.local.y);
    const double ahead = arc_[p.index] + p.local.x - s_ego;
    // Beside the path ahead (not in the ego's lane, where it is a leader, not a screen).
    if (lateral > 1.8 && lateral < 9.0 && ahead > -ego.length && ahead < to_junction + 25.0) {
      occluded = true;
      break;
    }
  }
  if (!occluded) return 1e9;
  // Slow enough to stop before the junction for whatever comes out from behind the screen.
  return std::max(kCreepSpeed,
                  std::sqrt(2.0 * kOcclusionBraking * std::max(to_junction - 1.0, 0.0)));
}

}  // namespace loopbench::agents
