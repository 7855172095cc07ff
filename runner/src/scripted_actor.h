// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include "loopbench/common/ids.h"
#include "loopbench/common/world_view.h"
#include "loopbench/scenarios/suite.h"

namespace loopbench::runner {

/// Drives one scripted actor of a suite route: waits, then keeps a constant velocity.
class ScriptedActorController {
 public:
  ScriptedActorController(const scenarios::ScriptedActorSpec& spec, ActorId id)
      : spec_(spec), id_(id), pose_(spec.pose) {}

  /// Advances one tick given the ego's position; returns the new pose and velocity.
  void Step(Vec2 ego_position, double dt);

  ActorId id() const { return id_; }
  const Pose2& pose() const { return pose_; }
  Vec2 velocity() const { return moving_ ? pose_.Forward() * spec_.speed : Vec2{}; }

 private:
  scenarios::ScriptedActorSpec spec_;
  ActorId id_;
  Pose2 pose_;
  bool moving_{false};
};

}  // namespace loopbench::runner
