// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include "loopbench/sim/actors.h"

#include <utility>

namespace loopbench::sim {

ActorBlueprint Blueprint(ActorSubtype subtype) {
  using enum ActorSubtype;
  constexpr ActorKind kV = ActorKind::kVehicle;
  constexpr ActorKind kS = ActorKind::kStatic;
  switch (subtype) {
    case kCar:
      return {kV, subtype, 4.5, 1.9, 1.5, false};
    case kVan:
      return {kV, subtype, 5.9, 2.0, 2.6, false};  // Mercedes Sprinter
    case kTruck:
      return {kV, subtype, 8.5, 2.5, 3.5, false};  // European HGV, cab + box
    case kBus:
      return {kV, subtype, 11.0, 2.5, 3.2, false};  // city bus
    case kEmergency:
      return {kV, subtype, 6.4, 2.4, 2.5, true};  // Ford ambulance, lights on
    case kBicycle:
      return {kV, subtype, 1.8, 0.6, 1.7, false};  // with its rider
    case kMotorbike:
      return {kV, subtype, 2.2, 0.8, 1.6, false};  // with its rider
    case kPedestrian:
      return {ActorKind::kPedestrian, subtype, 0.5, 0.5, 1.8, false};
    case kCone:
      return {kS, subtype, 0.4, 0.4, 0.7, false};
    case kBarrier:
      return {kS, subtype, 0.5, 2.0, 1.1, false};  // across the lane
    case kWarningSign:
      return {kS, subtype, 0.6, 1.6, 1.8, false};  // construction sign
    case kParkedCar:
      return {kS, subtype, 4.05, 1.71, 1.35, false};  // a car at scale 0.9
    case kAccident:
      return {kS, subtype, 3.0, 2.0, 1.0, false};  // debris between the cars
    case kOther:
      break;
  }
  return {kS, kOther, 1.0, 1.0, 1.0, false};
}

ActorSpec ActorSpec::Of(ActorSubtype subtype, const Pose2& pose, std::string name) {
  const ActorBlueprint blueprint = Blueprint(subtype);
  ActorSpec spec;
  spec.name = std::move(name);
  spec.kind = blueprint.kind;
  spec.subtype = subtype;
  spec.pose = pose;
  spec.length = blueprint.length;
  spec.width = blueprint.width;
  spec.height = blueprint.height;
  spec.lights_on = blueprint.lights_on;
  return spec;
}

}  // namespace loopbench::sim
