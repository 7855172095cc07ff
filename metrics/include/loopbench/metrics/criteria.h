// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "loopbench/common/trace.h"
#include "loopbench/metrics/route_record.h"

namespace loopbench::metrics {

/// How the route timeout (RouteTimeoutBehavior / Timeout) is computed.
enum class RouteTimeoutRule {
  /// Leaderboard 2.0 (Bench2Drive): min_timeout + sum of route metres advanced / (10 % of the
  /// speed limit there). Unreachable under the 4000-tick limit, kept for fidelity.
  kSpeedLimit,
  /// Leaderboard 1.0 (DOS): seconds_per_metre x route length + offset, fixed at the start.
  kPerMetre,
};

/// Bench2Drive's constants; a DOS profile changes some of them.
struct CriteriaParams {
  std::string profile{"bench2drive"};       ///< The profile's name, recorded with results.
  double route_completion_threshold{99.0};  ///< % above which the route can complete.
  double route_end_distance{10.0};          ///< m from the last point to complete.
  int route_completion_window{2};
  double blocked_speed{0.1};              ///< m/s.
  double blocked_time{60.0};              ///< s.
  Tick max_ticks{4000};                   ///< Bench2Drive's tick limit.
  double deviation_distance{30.0};        ///< m.
  double collision_min_ego_speed{0.1};    ///< m/s.
  double collision_same_actor_time{5.0};  ///< s.
  double collision_radius{5.0};           ///< m.
  double penalty_pedestrian{0.5};
  double penalty_vehicle{0.6};
  double penalty_layout{0.65};
  double penalty_red_light{0.7};
  double penalty_stop{0.8};
  double penalty_scenario_timeout{0.7};
  double penalty_yield_emergency{0.7};
  double outside_lanes_allowed_distance{0.5};  ///< m beyond half the lane width (ALLOWED_OUT).
  bool min_speed_checkpoints{true};  ///< MinimumSpeedRouteTest present (Bench2Drive only).
  RouteTimeoutRule route_timeout{RouteTimeoutRule::kSpeedLimit};
  double route_timeout_min{300.0};           ///< s, kSpeedLimit's MIN_TIMEOUT.
  double route_timeout_speed_fraction{0.1};  ///< kSpeedLimit's TIMEOUT_ROUTE_PERC / 100.
  double route_timeout_per_metre{0.8};       ///< s/m, kPerMetre.
  double route_timeout_offset{5.0};          ///< s, kPerMetre.
  /// m: a scenario triggers when the ego's route point is this close to its trigger (read by
  /// the scenario engine; the criteria do not use it).
  double scenario_trigger_distance{2.0};
};

/// Bench2Drive's protocol (the defaults).
CriteriaParams Bench2DriveProfile();
/// DOS (opendilab/DOS, Leaderboard 1.0): blocked after 180 s, route timeout 0.8 s/m x length +
/// 5 s, no tick limit, no min-speed checkpoints, 1.5 m scenario trigger.
CriteriaParams DosProfile();
/// "bench2drive" or "dos". @throws InputError for another name (`where` names the source).
CriteriaParams ProfileByName(const std::string& name, const std::string& where = "profile");

/// One infraction as loopbench's own per-route file lists it (Bench2Drive keeps only messages).
struct InfractionDetail {
  std::string key;          ///< Bench2Drive's infraction key, e.g. "collisions_vehicle".
  std::string message;      ///< Bench2Drive's message.
  double coefficient{1.0};  ///< The penalty factor it applied (1 when none).
  Tick tick{0};             ///< The tick it was registered on.
  Vec2 position;            ///< Ego centre then, world frame.
};

/// Why an episode ended, as far as the criteria know.
enum class EndReason { kNone, kCompleted, kDeviated, kBlocked, kTickLimit, kRouteTimeout };

/// Every route-level criterion, fed tick by tick. The same object scores a live episode and a
/// recorded trace, so the two cannot disagree. Pure: depends only on the header and the ticks.
class RouteEvaluator {
 public:
  RouteEvaluator(const TraceHeader& header, const CriteriaParams& params = {});
  ~RouteEvaluator();
  RouteEvaluator(RouteEvaluator&&) noexcept;

  /// Consumes one tick; returns the reason the route ends now, or kNone.
  EndReason Update(const TickRecord& tick);

  /// Route completion so far, percent.
  double route_completion() const;

  /// The record for the route as it stands. `status_override` (e.g. "Failed - Agent crashed")
  /// replaces the status the criteria would give.
  RouteRecord Finish(const std::string& status_override = "") const;

  /// Every event of Finish's record, in the record's order, with tick and position.
  std::vector<InfractionDetail> Details() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Scores a whole recorded trace.
RouteRecord EvaluateTrace(const Trace& trace, const CriteriaParams& params = {});

}  // namespace loopbench::metrics
