// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include "loopbench/agents/planner.h"

namespace loopbench::agents {

/// What CameraLanePlanner reads from one CAM_FRONT frame.
struct RoadEstimate {
  bool found{false};
  double lateral_offset{0.0};  ///< m, lane centre at the lookahead: positive right of the ego.
  double lookahead{0.0};       ///< m ahead of the camera where the offset was measured.
  double free_distance{0.0};   ///< m of road visible straight ahead before something else.
};

/// Camera-only reference planner: reads CAM_FRONT (no privileged information), finds the road
/// (grey, unsaturated pixels) below the horizon, keeps to the right lane (half a lane width in
/// from the road's right edge, by ground-plane geometry from the camera's height and field of
/// view), steers by pure pursuit towards that point, and slows for whatever ends the road ahead
/// in its path. At junctions (turn commands) it blends in the route's target point.
class CameraLanePlanner final : public Planner {
 public:
  void Reset(std::uint64_t seed) override;
  VehicleControl Step(const Observation& observation) override;
  bool privileged() const override { return false; }
  SensorRequest sensors() const override;

  /// The road estimate of one BGRA image from a forward camera at `height` m with horizontal
  /// field of view `fov` degrees.
  static RoadEstimate Analyse(const CameraImage& image, double height, double fov);

 private:
  double last_steer_{0.0};
};

}  // namespace loopbench::agents
