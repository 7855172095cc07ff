// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "loopbench/common/route.h"
#include "loopbench/common/world_view.h"

namespace loopbench {

/// Where the ego stands relative to the lanes, as Bench2Drive's OutsideRouteLanesTest and
/// RunningStopTest ask CARLA's map. Filled by the runner from the road network each tick.
struct LaneFacts {
  bool known{false};     ///< False when no lane queries were made: lane criteria skip the tick.
  int driving_lane{-1};  ///< Nearest driving lane (index in the net's lanes), -1 when none.
  double driving_distance{std::numeric_limits<double>::infinity()};  ///< m, ego centre to it.
  double driving_width{0.0};                                         ///< m.
  double driving_heading{0.0};      ///< rad, the lane's heading at the closest point.
  bool driving_in_junction{false};  ///< The nearest driving lane is inside a junction.
  double parking_distance{std::numeric_limits<double>::infinity()};  ///< m; inf when none.
  double parking_width{0.0};                                         ///< m.
  /// The ego's closest driving-lane point, then up to 8 points 0.5 m apart along the lane (the
  /// first successor at lane ends). Filled only within 4 m of a stop sign's trigger centre.
  std::vector<Vec2> lookahead;
};

/// An emergency vehicle of a YieldToEmergencyVehicleTest and its pose this tick.
struct EmergencyVehicleCheck {
  ActorId vehicle;
  Pose2 pose;
};

/// What the criteria need of one tick. Recorded by the runner after the world stepped.
struct TickRecord {
  Tick tick{0};
  EgoState ego;
  std::vector<ContactEvent> contacts;  ///< Contacts that began this tick, sorted by actor id.
  std::vector<SignalState> signals;    ///< One per TraceHeader::stop_lines entry, same order.
  int background_vehicle_count{0};     ///< Background vehicles alive this tick.
  double background_mean_speed{0.0};   ///< m/s, mean planar speed over them (0 when none).
  LaneFacts lane;                      ///< For the outside-lanes and stop-sign criteria.
  /// Bench2Drive's AC_SwitchActorBlockedTest: false while a scenario's ScenarioTimeout runs.
  bool blocked_test_active{true};
  /// SwitchWrongDirectionTest: false while a TwoWays scenario lets the ego use the other lane.
  bool wrong_direction_test_active{true};
  int scenario_timeouts{0};  ///< Scenario timeouts (ScenarioTimeoutTest) that expired this tick.
  std::vector<EmergencyVehicleCheck> emergency_vehicle_checks;  ///< Yield tests ending now.
  /// Yield tests still running after this tick (their scenario triggered and not ended). The
  /// criterion judges these too when the route ends, as Bench2Drive terminates every criterion.
  std::vector<EmergencyVehicleCheck> emergency_vehicles_active;
};

/// A stop sign as RunningStopTest sees it: its trigger volume, tested axis-aligned as CARLA does.
struct StopSign {
  std::string id;
  Vec2 centre;  ///< Trigger-volume centre, world frame.
  Vec2 extent;  ///< m, half sizes along world x and y.
};

/// What the criteria need of the episode that does not change per tick.
struct TraceHeader {
  std::string route_id;
  DenseRoute route;
  std::vector<StopLine> stop_lines;
  std::vector<StopSign> stop_signs;  ///< Stop signs near the route (empty when none).
};

/// A whole episode's record: metrics are pure functions of this.
struct Trace {
  TraceHeader header;
  std::vector<TickRecord> ticks;
};

}  // namespace loopbench
