// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <string>

#include "loopbench/common/pose2.h"
#include "loopbench/common/world_view.h"

namespace loopbench::sim {

/// The default shape of an actor subtype: footprint and height, about the size of the CARLA
/// blueprints Bench2Drive's scenarios spawn (e.g. vehicle.ford.ambulance for kEmergency).
struct ActorBlueprint {
  ActorKind kind{ActorKind::kVehicle};  ///< As the collision criteria count it.
  ActorSubtype subtype{ActorSubtype::kCar};
  double length{4.5};  ///< m, along the heading.
  double width{1.9};   ///< m.
  double height{1.5};  ///< m.
  bool lights_on{false};
};

/// The blueprint of `subtype`. Props (cones, barriers, signs, parked cars, accident debris) are
/// ActorKind::kStatic, pedestrians kPedestrian, the rest kVehicle.
ActorBlueprint Blueprint(ActorSubtype subtype);

/// A scripted actor or prop to add to the world. Start from Of() and change what differs.
struct ActorSpec {
  std::string name;  ///< Named in set-up errors, e.g. "ParkingCutIn_1/parked".
  ActorKind kind{ActorKind::kVehicle};
  ActorSubtype subtype{ActorSubtype::kCar};
  Pose2 pose;          ///< Centre of the footprint.
  double length{4.5};  ///< m.
  double width{1.9};   ///< m.
  double height{1.5};  ///< m.
  bool lights_on{false};
  double door_extent{1.0};  ///< m an open door adds to the footprint's width on its side.
  /// Checked at AddActor: the centre must lie within this many metres of a lane's edge (any lane
  /// type), else the actor is off the map.
  double max_distance_off_lane{5.0};

  /// The blueprint's shape at `pose`.
  static ActorSpec Of(ActorSubtype subtype, const Pose2& pose, std::string name);
};

}  // namespace loopbench::sim
