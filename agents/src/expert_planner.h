// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <vector>

#include "loopbench/agents/planner.h"

#include "route_following.h"

namespace loopbench::agents {

/// Tunable constants of the rule-based expert.
struct ExpertParams {
  double horizon{60.0};             ///< m of route scanned for obstacles and stop lines.
  double corridor_half_width{1.3};  ///< m beyond the obstacle's half width.
  double time_headway{1.5};         ///< s, IDM T.
  double min_gap{4.0};              ///< m, IDM s0 (bumper to bumper).
  double comfortable_braking{3.0};  ///< m/s^2, IDM b.
  double max_acceleration{2.0};     ///< m/s^2, IDM a.
  double prediction_time{1.0};      ///< s: actors are also checked where they will be then.
  bool react_to_actors{true};
  bool react_to_lights{true};
  bool bypass_obstacles{true};  ///< Pass stopped scenario obstacles that block the lane.
  double bypass_detect_range{
      40.0};                     ///< m ahead within which a blocking obstacle is planned around.
  double bypass_margin{0.6};     ///< m of lateral clearance kept from a passed obstacle.
  double bypass_ramp{10.0};      ///< m over which the ego shifts sideways (and back).
  double bypass_wait_gap{9.0};   ///< m behind the obstacle where the ego waits for a gap.
  double bypass_hold_time{2.0};  ///< s held up behind an obstacle before passing it.
  double bypass_speed{8.0};      ///< m/s, speed cap while shifted.
};

/// The privileged rule-based planner: follows the route by pure pursuit, keeps an IDM gap to
/// whatever is in its corridor, and stops at red (and catchable yellow) lights.
class ExpertPlanner final : public Planner {
 public:
  explicit ExpertPlanner(const ExpertParams& params = {}) : params_(params) {}
  void Reset(std::uint64_t seed) override;
  VehicleControl Step(const Observation& observation) override;
  bool privileged() const override { return true; }

 private:
  /// Bumper-to-bumper gap (m) and speed along the route (m/s) of the closest thing ahead.
  struct Leader {
    double gap{1e9};
    double speed{0.0};
  };
  Leader FindLeader(const Observation& observation) const;
  /// Plans a sideways pass around stopped scenario obstacles blocking the route ahead: sets
  /// bypass_ when the gap to other traffic (oncoming included) allows it, else
  /// waiting_for_gap_.
  void PlanBypass(const Observation& observation);
  /// Whether traffic other than the obstacles leaves room for the pass in `profile`.
  bool BypassIsClear(const Observation& observation, const LateralProfile& profile,
                     const std::vector<size_t>& cluster) const;
  double IdmAcceleration(double speed, double desired_speed, const Leader& leader) const;

  ExpertParams params_;
  RouteFollower follower_;
  LateralProfile bypass_;    ///< Active sideways shift; offset 0 when none.
  std::vector<double> arc_;  ///< Cumulative arc length (m) of the route, by index.
  const DenseRoute* arc_route_{nullptr};
  bool waiting_for_gap_{false};  ///< A bypass is planned but traffic does not allow it yet.
  size_t wait_index_{0};         ///< Route index where the full sideways shift must begin.
  double held_since_{0.0};       ///< s: last time the ego moved at 1 m/s or more.
};

}  // namespace loopbench::agents
