// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#pragma once

namespace loopbench {

/// CARLA-style vehicle control, as a planner returns it.
struct VehicleControl {
  double steer{0.0};     ///< [-1, 1]; positive steers right, as in CARLA.
  double throttle{0.0};  ///< [0, 1].
  double brake{0.0};     ///< [0, 1].
  bool hand_brake{false};
  bool reverse{false};
};

/// Throws std::invalid_argument naming the field when a value is NaN, infinite or out of range.
void ValidateControl(const VehicleControl& control);

}  // namespace loopbench
