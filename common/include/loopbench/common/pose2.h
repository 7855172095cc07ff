// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include "loopbench/common/vec2.h"

namespace loopbench {

/// A planar pose in the world frame: position in metres, heading in radians counter-clockwise
/// from +x (east).
struct Pose2 {
  Vec2 position;
  double heading{0.0};

  Vec2 Forward() const { return UnitVector(heading); }
  Vec2 Left() const { return LeftNormal(Forward()); }
  /// A point given in this pose's frame (x forward, y left) expressed in the world frame.
  Vec2 ToWorld(Vec2 local) const { return position + Forward() * local.x + Left() * local.y; }
  /// A world point expressed in this pose's frame (x forward, y left).
  Vec2 ToLocal(Vec2 world) const {
    const Vec2 d = world - position;
    return {Dot(d, Forward()), Dot(d, Left())};
  }
  bool operator==(const Pose2&) const = default;
};

}  // namespace loopbench
