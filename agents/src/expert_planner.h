// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#pragma once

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
  double IdmAcceleration(double speed, double desired_speed, const Leader& leader) const;

  ExpertParams params_;
  RouteFollower follower_;
};

}  // namespace loopbench::agents
