// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// YieldToEmergencyVehicleTest, ScenarioTimeoutTest and the route timeout, from what the scenario
// engine and the route report per tick.
#include <cmath>

#include "criteria_internal.h"
#include "py_format.h"

namespace loopbench::metrics::internal {

ScenarioCriteria::ScenarioCriteria(const CriteriaParams& params)
    : yield_coefficient_(params.penalty_yield_emergency),
      timeout_coefficient_(params.penalty_scenario_timeout) {}

namespace {
// YieldToEmergencyVehicleTest.update(): FAILURE while the ego is still ahead of the vehicle.
bool EgoAhead(const EmergencyVehicleCheck& check, Vec2 ego_position) {
  return Dot(check.pose.Forward(), ego_position - check.pose.position) > 0.0;
}
}  // namespace

void ScenarioCriteria::Update(const TickRecord& tick) {
  for (const EmergencyVehicleCheck& check : tick.emergency_vehicle_checks) {
    if (EgoAhead(check, tick.ego.pose.position)) {
      events_.push_back({"yield_emergency_vehicle_infractions",
                         "Agent failed to yield to an emergency vehicle", yield_coefficient_});
    }
  }
  for (int i = 0; i < tick.scenario_timeouts; ++i) {
    events_.push_back({"scenario_timeouts", "Agent timed out a scenario", timeout_coefficient_});
  }
  running_ = tick.emergency_vehicles_active;
  last_ego_position_ = tick.ego.pose.position;
}

std::vector<CriterionEvent> ScenarioCriteria::TerminationEvents() const {
  // Bench2Drive terminates every criterion at the route's end, so a yield test whose scenario
  // is still running reports its last update's verdict then.
  std::vector<CriterionEvent> events;
  for (const EmergencyVehicleCheck& check : running_) {
    if (EgoAhead(check, last_ego_position_)) {
      events.push_back({"yield_emergency_vehicle_infractions",
                        "Agent failed to yield to an emergency vehicle", yield_coefficient_});
    }
  }
  return events;
}

namespace {
// RouteTimeoutBehavior's own passed-waypoint window.
constexpr int kTimeoutWindow = 3;
}  // namespace

RouteTimeoutCriterion::RouteTimeoutCriterion(const DenseRoute& route, const CriteriaParams& params)
    : rule_(params.route_timeout),
      speed_fraction_(params.route_timeout_speed_fraction),
      tracker_(route, kTimeoutWindow),
      accum_meters_(AccumulatedMeters(route)) {
  for (const RoutePoint& point : route.points) speed_limits_.push_back(point.speed_limit);
  if (rule_ == RouteTimeoutRule::kSpeedLimit) {
    timeout_ = params.route_timeout_min;
  } else {
    // Leaderboard 1.0 truncates with int().
    timeout_ = std::floor(params.route_timeout_per_metre * accum_meters_.back() +
                          params.route_timeout_offset);
  }
}

bool RouteTimeoutCriterion::Update(const TickRecord& tick) {
  if (failed_) return false;
  if (!first_tick_) first_tick_ = tick.tick;
  if (rule_ == RouteTimeoutRule::kSpeedLimit) {
    tracker_.Update(tick.ego.pose.position);
    const std::size_t index = tracker_.index();
    if (index > last_index_) {
      const double speed = speed_limits_[index] * speed_fraction_;
      if (speed > 0.0) timeout_ += (accum_meters_[index] - accum_meters_[last_index_]) / speed;
      last_index_ = index;
    }
  }
  const double elapsed = TickToSeconds(tick.tick - *first_tick_);
  const bool timed_out =
      rule_ == RouteTimeoutRule::kSpeedLimit ? elapsed > timeout_ : elapsed >= timeout_;
  if (!timed_out) return false;
  failed_ = true;
  events_.push_back({"route_timeout", "Route timeout.", 1.0});
  return true;
}

}  // namespace loopbench::metrics::internal
