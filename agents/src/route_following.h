// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include "loopbench/common/control.h"
#include "loopbench/common/route.h"
#include "loopbench/common/world_view.h"

namespace loopbench::agents {

/// The vehicle constants the built-in planners assume (CARLA's Lincoln MKZ 2020).
inline constexpr double kWheelbase = 2.875;       ///< m.
inline constexpr double kMaxSteerAngle = 1.2217;  ///< rad at |steer| = 1.
inline constexpr double kMaxAcceleration = 3.5;   ///< m/s^2 at full throttle.
inline constexpr double kMaxBraking = 8.0;        ///< m/s^2 at full brake.

/// A lateral shift of the route (m, positive left) by route index: zero outside
/// [ramp_in_start, ramp_out_end], `offset` over [full_start, full_end], linear in between.
struct LateralProfile {
  size_t ramp_in_start{0};
  size_t full_start{0};
  size_t full_end{0};
  size_t ramp_out_end{0};
  double offset{0.0};

  double At(size_t index) const;
  /// The route point `index` moved sideways by At(index).
  Vec2 Shifted(const DenseRoute& route, size_t index) const;
};

/// Follows a dense route: tracks the ego's route index and steers by pure pursuit.
class RouteFollower {
 public:
  /// Advances the route index to the point closest to the ego (searching forward only, so a
  /// looping route is never short-cut). Returns it.
  size_t UpdateIndex(const DenseRoute& route, const EgoState& ego);
  size_t index() const { return index_; }

  /// Steer in [-1, 1] (CARLA sign: positive right) towards the route point `lookahead` m ahead.
  double PurePursuitSteer(const DenseRoute& route, const EgoState& ego) const;
  /// The same towards the route shifted sideways by `profile`.
  double PurePursuitSteer(const DenseRoute& route, const EgoState& ego,
                          const LateralProfile& profile) const;

  /// The highest speed at which the route's curvature within `horizon` m keeps lateral
  /// acceleration under `max_lateral_acceleration`, capped by the speed limits there. m/s.
  double CurveSpeed(const DenseRoute& route, double horizon = 30.0,
                    double max_lateral_acceleration = 2.5) const;

 private:
  size_t index_{0};
};

/// Turns a desired longitudinal acceleration (m/s^2) into throttle and brake.
VehicleControl AccelerationToControl(double acceleration, double speed);

}  // namespace loopbench::agents
