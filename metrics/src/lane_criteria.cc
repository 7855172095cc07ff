// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// OutsideRouteLanesTest and RunningStopTest (Bench2Drive's atomic_criteria.py) on the lane facts
// the runner records per tick from the road network.
#include <cmath>
#include <numbers>

#include "criteria_internal.h"
#include "py_format.h"

namespace loopbench::metrics::internal {

namespace {
/// CARLA's `yaw % 360` in degrees, from a heading in radians (Python's modulo: never negative).
double YawDegrees(double heading) {
  const double degrees = heading * 180.0 / std::numbers::pi;
  const double wrapped = std::fmod(degrees, 360.0);
  return wrapped < 0.0 ? wrapped + 360.0 : wrapped;
}
double Modulo360(double degrees) {
  const double wrapped = std::fmod(degrees, 360.0);
  return wrapped < 0.0 ? wrapped + 360.0 : wrapped;
}
}  // namespace

OutsideRouteLanesCriterion::OutsideRouteLanesCriterion(const DenseRoute& route,
                                                       const CriteriaParams& params)
    : allowed_out_distance_(params.outside_lanes_allowed_distance) {
  for (const RoutePoint& point : route.points) {
    positions_.push_back(point.pose.position);
    forwards_.push_back(point.pose.Forward());
  }
}

void OutsideRouteLanesCriterion::UpdateOutsideDrivingLanes(const LaneFacts& lane) {
  // The closer of the nearest driving and parking lane centres decides (driving on a tie is
  // Bench2Drive's `driving_distance >= parking_distance` picking parking).
  double distance = lane.driving_distance;
  double width = lane.driving_width;
  if (lane.driving_distance >= lane.parking_distance) {
    distance = lane.parking_distance;
    width = lane.parking_width;
  }
  outside_lane_active_ = distance > width / 2.0 + allowed_out_distance_;
}

void OutsideRouteLanesCriterion::UpdateWrongLane(const LaneFacts& lane, double ego_heading) {
  if (!has_last_) {
    // The criterion starts with the ego's own waypoint as the "last" one.
    last_lane_ = lane.driving_lane;
    last_heading_ = lane.driving_heading;
    last_in_junction_ = lane.driving_in_junction;
    has_last_ = true;
  }
  if (lane.driving_in_junction) {
    wrong_lane_active_ = false;  // lanes are too chaotic in junctions
  } else if (lane.driving_lane != last_lane_) {
    if (last_in_junction_) {
      // Just left a junction: compare the lane with the ego's own heading.
      const double angle = Modulo360(YawDegrees(lane.driving_heading) - YawDegrees(ego_heading));
      wrong_lane_active_ = !(angle < kMaxVehicleAngle || angle > 360.0 - kMaxVehicleAngle);
    } else {
      // A lane whose direction jumps by about 180 degrees: going out or coming back.
      const double angle = Modulo360(YawDegrees(lane.driving_heading) - YawDegrees(last_heading_));
      if (kMaxWaypointAngle < angle && angle < 360.0 - kMaxWaypointAngle) {
        wrong_lane_active_ = !wrong_lane_active_;
      }
    }
  }
  last_lane_ = lane.driving_lane;
  last_heading_ = lane.driving_heading;
  last_in_junction_ = lane.driving_in_junction;
}

void OutsideRouteLanesCriterion::Update(const TickRecord& tick) {
  wrong_direction_active_ = tick.wrong_direction_test_active;
  if (tick.lane.known) {
    UpdateOutsideDrivingLanes(tick.lane);
    UpdateWrongLane(tick.lane, tick.ego.pose.heading);
  }
  const bool wrong = outside_lane_active_ || (wrong_direction_active_ && wrong_lane_active_);
  const Vec2 location = tick.ego.pose.position;
  const std::size_t end = std::min(current_index_ + kWindow + 1, positions_.size());
  for (std::size_t index = current_index_ + 1; index < end; ++index) {
    if (Dot(location - positions_[index], forwards_[index]) <= 0.0) continue;
    const double step = Distance(positions_[index], positions_[current_index_]);
    total_distance_ += step;
    if (wrong) wrong_distance_ += step;
    current_index_ = index;
  }
}

std::optional<CriterionEvent> OutsideRouteLanesCriterion::TerminationEvent() const {
  if (!(wrong_distance_ > 0.0)) return std::nullopt;
  const double percentage = wrong_distance_ / total_distance_ * 100.0;
  return CriterionEvent{"outside_route_lanes",
                        "Agent went outside its route lanes for about " +
                            PyFloat(PyRound(wrong_distance_, 3)) + " meters (" +
                            PyFloat(PyRound(percentage, 2)) + "% of the completed route)",
                        1.0 - percentage / 100.0};
}

StopSignCriterion::StopSignCriterion(const std::vector<StopSign>& stop_signs,
                                     const CriteriaParams& params)
    : stop_signs_(stop_signs), coefficient_(params.penalty_stop) {}

bool StopSignCriterion::Affected(const LaneFacts& lane, const StopSign& sign) const {
  if (lane.lookahead.empty()) return false;
  if (Distance(sign.centre, lane.lookahead.front()) > kProximity) return false;
  constexpr double kMultiplier = 1.2;
  for (const Vec2 point : lane.lookahead) {
    // CARLA's point_inside_boundingbox: axis-aligned, strict.
    const double dx = point.x - (sign.centre.x - kMultiplier * sign.extent.x);
    const double dy = point.y - (sign.centre.y - kMultiplier * sign.extent.y);
    if (dx > 0.0 && dx < 2.0 * kMultiplier * sign.extent.x && dy > 0.0 &&
        dy < 2.0 * kMultiplier * sign.extent.y) {
      return true;
    }
  }
  return false;
}

void StopSignCriterion::Update(const TickRecord& tick) {
  if (stop_signs_.empty() || !tick.lane.known) return;
  const LaneFacts& lane = tick.lane;
  if (!target_) {
    const Vec2 forward = tick.ego.pose.Forward();
    if (Dot(tick.ego.velocity, forward) < -0.17) return;                 // reversing
    if (Dot(forward, UnitVector(lane.driving_heading)) < -0.17) return;  // against the lane
    for (std::size_t i = 0; i < stop_signs_.size(); ++i) {
      if (Affected(lane, stop_signs_[i])) {
        target_ = i;
        break;
      }
    }
    return;  // Bench2Drive checks the stop from the next tick on
  }
  if (!stop_completed_ && tick.ego.speed() < kSpeedThreshold) stop_completed_ = true;
  if (Affected(lane, stop_signs_[*target_])) return;
  if (!stop_completed_ && last_failed_ != target_) {
    const StopSign& sign = stop_signs_[*target_];
    events_.push_back({"stop_infraction",
                       "Agent ran a stop with id=" + sign.id + " at " + LocationText(sign.centre),
                       coefficient_});
    last_failed_ = target_;
  }
  target_.reset();
  stop_completed_ = false;
}

}  // namespace loopbench::metrics::internal
