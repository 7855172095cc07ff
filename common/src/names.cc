// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include "loopbench/common/ids.h"
#include "loopbench/common/route.h"

namespace loopbench {

std::string_view ToString(ActorKind kind) {
  switch (kind) {
    case ActorKind::kVehicle:
      return "vehicle";
    case ActorKind::kPedestrian:
      return "pedestrian";
    case ActorKind::kStatic:
      return "static";
  }
  return "unknown";
}

std::string_view ToString(RoadOption option) {
  switch (option) {
    case RoadOption::kVoid:
      return "VOID";
    case RoadOption::kLeft:
      return "LEFT";
    case RoadOption::kRight:
      return "RIGHT";
    case RoadOption::kStraight:
      return "STRAIGHT";
    case RoadOption::kLaneFollow:
      return "LANEFOLLOW";
    case RoadOption::kChangeLaneLeft:
      return "CHANGELANELEFT";
    case RoadOption::kChangeLaneRight:
      return "CHANGELANERIGHT";
  }
  return "VOID";
}

}  // namespace loopbench
