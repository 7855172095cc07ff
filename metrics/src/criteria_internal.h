// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#pragma once

// The individual Bench2Drive criteria RouteEvaluator folds together. Each one mirrors one class
// of scenario_runner's atomic_criteria.py (Bench2Drive fork) on the 2D trace.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "loopbench/common/route.h"
#include "loopbench/common/trace.h"
#include "loopbench/metrics/criteria.h"

namespace loopbench::metrics::internal {

/// One traffic event: the infraction key it is listed under, its message and its penalty
/// coefficient (1.0 when it does not penalise).
struct CriterionEvent {
  std::string key;
  std::string message;
  double coefficient{1.0};
};

/// Cumulative arc length at each route point, metres (accum[0] == 0).
std::vector<double> AccumulatedMeters(const DenseRoute& route);

/// Bench2Drive's passed-waypoint rule: for index in [idx, min(idx + window + 1, N)), the ego has
/// passed the point when (ego - point) . point_forward > 0, and idx becomes that index.
class PassedWaypointTracker {
 public:
  PassedWaypointTracker(const DenseRoute& route, int window);
  void Update(Vec2 ego_position);
  std::size_t index() const { return index_; }

 private:
  std::vector<Vec2> positions_;
  std::vector<Vec2> forwards_;
  std::size_t window_;
  std::size_t index_{0};
};

/// RouteCompletionTest: RC in percent, rounded to 2 decimals; SUCCESS at > 99 % and < 10 m.
class RouteCompletionCriterion {
 public:
  RouteCompletionCriterion(const DenseRoute& route, const CriteriaParams& params);
  /// Returns true on the tick the route is completed.
  bool Update(Vec2 ego_position);
  double route_completion() const { return route_completion_; }
  bool completed() const { return completed_; }

 private:
  PassedWaypointTracker tracker_;
  std::vector<double> accum_percent_;
  Vec2 target_;
  double threshold_;
  double end_distance_;
  double route_completion_{0.0};
  bool completed_{false};
};

/// InRouteTest(offroad_max=30): fails at >= offroad_max from the closest point of
/// [cur, cur + 5], or when the route distance advanced while >= offroad_max / 2 away exceeds
/// 30 % of the route.
class RouteDeviationCriterion {
 public:
  RouteDeviationCriterion(const DenseRoute& route, const CriteriaParams& params);
  /// Returns true on the tick the ego deviates.
  bool Update(Vec2 ego_position);
  const std::vector<CriterionEvent>& events() const { return events_; }

 private:
  static constexpr std::size_t kWindow = 5;
  static constexpr double kMaxRoutePercentage = 30.0;
  std::vector<Vec2> positions_;
  std::vector<double> accum_meters_;
  double offroad_max_;
  double offroad_min_;
  std::size_t current_index_{0};
  double out_route_distance_{0.0};
  bool in_safe_route_{true};
  bool failed_{false};
  std::vector<CriterionEvent> events_;
};

/// ActorBlockedTest: speed < min_speed continuously for more than max_time.
class BlockedCriterion {
 public:
  explicit BlockedCriterion(const CriteriaParams& params);
  /// Returns true on the tick the ego counts as blocked.
  bool Update(const TickRecord& tick);
  const std::vector<CriterionEvent>& events() const { return events_; }

 private:
  double min_speed_;
  double max_time_;
  bool active_{true};                    ///< AC_SwitchActorBlockedTest as last seen.
  std::optional<Tick> last_valid_tick_;  ///< The last tick the ego moved (or the start).
  bool failed_{false};
  std::vector<CriterionEvent> events_;
};

/// CollisionTest with Bench2Drive's de-duplication (slow ego, same id within 5 s, 5 m radius).
class CollisionCriterion {
 public:
  explicit CollisionCriterion(const CriteriaParams& params);
  void Update(const TickRecord& tick);
  const std::vector<CriterionEvent>& events() const { return events_; }

 private:
  CriteriaParams params_;
  std::optional<ActorId> last_id_;
  Tick last_tick_{0};
  std::optional<Vec2> last_location_;
  std::vector<CriterionEvent> events_;
};

/// RunningRedLightTest on the header's stop lines.
class RedLightCriterion {
 public:
  RedLightCriterion(const std::vector<StopLine>& stop_lines, const CriteriaParams& params);
  void Update(const TickRecord& tick);
  const std::vector<CriterionEvent>& events() const { return events_; }

 private:
  std::vector<StopLine> stop_lines_;
  double coefficient_;
  std::string last_red_line_;  ///< (signal|lane) of the last line counted, empty at first.
  std::vector<CriterionEvent> events_;
};

/// MinimumSpeedRouteTest(checkpoints=20): logs the ego's mean speed against the background's
/// at every 1/20 of the route (no penalty), plus once at the end when progress > 95 %.
class MinSpeedCriterion {
 public:
  static constexpr int kCheckpoints = 20;
  MinSpeedCriterion(const DenseRoute& route, const CriteriaParams& params);
  void Update(const TickRecord& tick);
  const std::vector<CriterionEvent>& events() const { return events_; }
  /// The event the criterion adds when it terminates now, if any.
  std::optional<CriterionEvent> TerminationEvent() const;

 private:
  CriterionEvent CheckpointEvent() const;

  PassedWaypointTracker tracker_;
  std::vector<double> accum_meters_;
  double checkpoint_distance_;
  double current_distance_{0.0};
  double ego_speed_sum_{0.0};
  double background_speed_sum_{0.0};
  int speed_points_{0};
  std::vector<CriterionEvent> events_;
};

/// OutsideRouteLanesTest: the share of the route driven off the driving/parking lanes or in a
/// wrong-direction lane (ignored in junctions and while a scenario switches it off), counted
/// between passed route points (window 3). One event at the end, penalty x (1 - pct/100).
class OutsideRouteLanesCriterion {
 public:
  OutsideRouteLanesCriterion(const DenseRoute& route, const CriteriaParams& params);
  void Update(const TickRecord& tick);
  /// The event the criterion adds when it terminates now, if the ego was ever outside.
  std::optional<CriterionEvent> TerminationEvent() const;
  double wrong_distance() const { return wrong_distance_; }
  double total_distance() const { return total_distance_; }

 private:
  static constexpr std::size_t kWindow = 3;
  static constexpr double kMaxVehicleAngle = 120.0;   // degrees
  static constexpr double kMaxWaypointAngle = 150.0;  // degrees
  void UpdateOutsideDrivingLanes(const LaneFacts& lane);
  void UpdateWrongLane(const LaneFacts& lane, double ego_heading);

  std::vector<Vec2> positions_;
  std::vector<Vec2> forwards_;
  double allowed_out_distance_;
  std::size_t current_index_{0};
  bool outside_lane_active_{false};
  bool wrong_lane_active_{false};
  bool wrong_direction_active_{true};
  bool has_last_{false};
  int last_lane_{-1};
  double last_heading_{0.0};
  bool last_in_junction_{false};
  double total_distance_{0.0};
  double wrong_distance_{0.0};
};

/// RunningStopTest: the ego must drop below 0.1 m/s while a stop sign affects it (its lane point,
/// within 4 m of the trigger centre, or one of the 8 look-ahead points, inside the trigger box
/// x 1.2); leaving the area without having stopped is one infraction (0.8).
class StopSignCriterion {
 public:
  StopSignCriterion(const std::vector<StopSign>& stop_signs, const CriteriaParams& params);
  void Update(const TickRecord& tick);
  const std::vector<CriterionEvent>& events() const { return events_; }

 private:
  static constexpr double kProximity = 4.0;       // m
  static constexpr double kSpeedThreshold = 0.1;  // m/s
  bool Affected(const LaneFacts& lane, const StopSign& sign) const;

  std::vector<StopSign> stop_signs_;
  double coefficient_;
  std::optional<std::size_t> target_;
  bool stop_completed_{false};
  std::optional<std::size_t> last_failed_;
  std::vector<CriterionEvent> events_;
};

/// YieldToEmergencyVehicleTest and ScenarioTimeoutTest, from the events the scenario engine
/// reports per tick. A yield test fails when, on its last update, the ego is ahead of the
/// emergency vehicle (ev_forward . (ego - ev) > 0); it terminates when its scenario ends
/// (TickRecord::emergency_vehicle_checks) or, still running, when the route ends
/// (TerminationEvents on the last tick's TickRecord::emergency_vehicles_active).
class ScenarioCriteria {
 public:
  explicit ScenarioCriteria(const CriteriaParams& params);
  void Update(const TickRecord& tick);
  const std::vector<CriterionEvent>& events() const { return events_; }
  /// The events the yield tests still running add when the route ends now.
  std::vector<CriterionEvent> TerminationEvents() const;

 private:
  double yield_coefficient_;
  double timeout_coefficient_;
  Vec2 last_ego_position_;
  std::vector<EmergencyVehicleCheck> running_;  ///< The last tick's running yield tests.
  std::vector<CriterionEvent> events_;
};

/// RouteTimeoutBehavior (Leaderboard 2.0) or the fixed route timeout of Leaderboard 1.0.
class RouteTimeoutCriterion {
 public:
  RouteTimeoutCriterion(const DenseRoute& route, const CriteriaParams& params);
  /// Returns true on the tick the route times out.
  bool Update(const TickRecord& tick);
  const std::vector<CriterionEvent>& events() const { return events_; }
  double timeout() const { return timeout_; }

 private:
  RouteTimeoutRule rule_;
  double speed_fraction_;
  PassedWaypointTracker tracker_;
  std::vector<double> accum_meters_;
  std::vector<double> speed_limits_;
  std::size_t last_index_{0};
  double timeout_;
  std::optional<Tick> first_tick_;
  bool failed_{false};
  std::vector<CriterionEvent> events_;
};

}  // namespace loopbench::metrics::internal
