// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "loopbench/common/trace.h"
#include "loopbench/metrics/route_record.h"

namespace loopbench::metrics {

/// Bench2Drive's constants; a DOS profile changes some of them.
struct CriteriaParams {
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
};

/// Why an episode ended, as far as the criteria know.
enum class EndReason { kNone, kCompleted, kDeviated, kBlocked, kTickLimit };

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

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Scores a whole recorded trace.
RouteRecord EvaluateTrace(const Trace& trace, const CriteriaParams& params = {});

}  // namespace loopbench::metrics
