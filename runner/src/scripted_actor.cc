// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include "scripted_actor.h"

namespace loopbench::runner {

void ScriptedActorController::Step(Vec2 ego_position, double dt) {
  if (!moving_ && spec_.speed > 0.0 &&
      (spec_.trigger_distance <= 0.0 ||
       Distance(ego_position, spec_.pose.position) <= spec_.trigger_distance)) {
    moving_ = true;
  }
  if (moving_) pose_.position = pose_.position + pose_.Forward() * (spec_.speed * dt);
}

}  // namespace loopbench::runner
