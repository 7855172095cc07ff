// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// ActorBlockedTest(min_speed=0.1, max_time=60) as Bench2Drive configures it.
#include "criteria_internal.h"
#include "py_format.h"

namespace loopbench::metrics::internal {

BlockedCriterion::BlockedCriterion(const CriteriaParams& params)
    : min_speed_(params.blocked_speed), max_time_(params.blocked_time) {}

bool BlockedCriterion::Update(const TickRecord& tick) {
  if (failed_) return false;
  // A tick stands for kTickSeconds of driving: before the first tick the ego was "valid".
  if (!last_valid_tick_) last_valid_tick_ = tick.tick - 1;
  // A scenario's ScenarioTimeout switches the test off and on again; each switch restarts the
  // clock, as the blackboard message does.
  if (tick.blocked_test_active != active_) {
    active_ = tick.blocked_test_active;
    last_valid_tick_ = tick.tick;
  }
  if (!active_) return false;
  if (tick.ego.speed() >= min_speed_) {
    last_valid_tick_ = tick.tick;
    return false;
  }
  // Whole ticks, so the threshold does not depend on accumulated floating-point time.
  if (TickToSeconds(tick.tick - *last_valid_tick_) <= max_time_) return false;
  failed_ = true;
  events_.push_back(
      {"vehicle_blocked", "Agent got blocked at " + LocationText(tick.ego.pose.position), 1.0});
  return true;
}

}  // namespace loopbench::metrics::internal
