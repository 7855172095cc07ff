// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include "loopbench/common/control.h"
#include "loopbench/common/world_view.h"

namespace loopbench::sim {

/// Parameters of the ego's kinematic bicycle; defaults approximate the Lincoln MKZ 2020.
struct EgoModelParams {
  double wheelbase{2.875};              ///< m.
  double rear_axle_to_centre{1.4375};   ///< m, from the rear axle forward to the box centre.
  double length{4.89};                  ///< m.
  double width{2.12};                   ///< m.
  double max_steer_angle{1.2217};       ///< rad (70 degrees), reached at |steer| = 1.
  double max_steer_rate{4.0};           ///< rad/s of front-wheel angle.
  double max_acceleration{3.5};         ///< m/s^2 at full throttle from rest.
  double max_braking{8.0};              ///< m/s^2 at full brake.
  double hand_brake_deceleration{6.0};  ///< m/s^2.
  double drag_coefficient{0.0025};      ///< 1/m: deceleration drag * v^2.
  double rolling_resistance{0.15};      ///< m/s^2 when moving without throttle.
  double max_speed{40.0};               ///< m/s.
  double max_reverse_speed{5.0};        ///< m/s.
};

/// The ego's kinematic bicycle with actuator limits. Reference point: the box centre.
class EgoModel {
 public:
  EgoModel(const EgoModelParams& params, const Pose2& start, double start_speed = 0.0);

  /// Advances by `dt` seconds under `control` (validated by the caller).
  void Step(const VehicleControl& control, double dt);

  const EgoState& state() const { return state_; }
  const EgoModelParams& params() const { return params_; }

 private:
  EgoModelParams params_;
  EgoState state_;
  double speed_{0.0};  ///< m/s along the heading, signed.
};

}  // namespace loopbench::sim
