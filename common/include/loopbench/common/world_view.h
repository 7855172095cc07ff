// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "loopbench/common/ids.h"
#include "loopbench/common/pose2.h"
#include "loopbench/common/time.h"

namespace loopbench {

/// Kinematic state of the ego vehicle at the end of a tick (world frame, SI units).
struct EgoState {
  Pose2 pose;               ///< Centre of the vehicle's bounding box.
  Vec2 velocity;            ///< m/s.
  Vec2 acceleration;        ///< m/s^2.
  double yaw_rate{0.0};     ///< rad/s, counter-clockwise positive.
  double steer_angle{0.0};  ///< rad, front wheel angle, positive to the left.
  double length{4.89};      ///< m, bounding box (Lincoln MKZ 2020).
  double width{2.12};       ///< m.

  double speed() const { return Norm(velocity); }
  /// Signed speed along the heading, m/s (negative when reversing).
  double forward_speed() const { return Dot(velocity, pose.Forward()); }
};

/// What an actor looks like, finer than ActorKind: cameras pick meshes and sizes by it.
enum class ActorSubtype : std::uint8_t {
  kCar,
  kVan,
  kTruck,
  kBus,
  kEmergency,  ///< An emergency vehicle (ambulance, police car, fire truck).
  kBicycle,
  kMotorbike,
  kPedestrian,
  kCone,
  kBarrier,
  kWarningSign,  ///< A construction or warning triangle sign.
  kParkedCar,    ///< A static parked vehicle (Bench2Drive's scenery, kind kStatic).
  kAccident,     ///< Debris of an accident scene (kind kStatic).
  kOther,
};

/// The subtype's name, lower_snake (e.g. "warning_sign").
constexpr std::string_view ToString(ActorSubtype subtype) {
  constexpr std::string_view kNames[] = {
      "car",        "van",  "truck",   "bus",          "emergency",  "bicycle",  "motorbike",
      "pedestrian", "cone", "barrier", "warning_sign", "parked_car", "accident", "other"};
  return kNames[static_cast<std::size_t>(subtype)];
}

/// Which side of a vehicle a door opens on, seen from the vehicle.
enum class DoorSide : std::uint8_t { kNone, kLeft, kRight };

/// Another actor as every consumer outside sim/ sees it.
struct ActorView {
  ActorId id;
  ActorKind kind{ActorKind::kVehicle};
  Pose2 pose;              ///< Centre of the footprint.
  Vec2 velocity;           ///< m/s.
  double length{4.5};      ///< m, along the heading.
  double width{1.9};       ///< m.
  bool background{false};  ///< Driven by SUMO's background traffic (Bench2Drive's 'background').
  ActorSubtype subtype{ActorSubtype::kCar};
  double height{1.5};              ///< m, for the cameras.
  bool lights_on{false};           ///< Emergency lights flashing (emergency vehicles).
  DoorSide door{DoorSide::kNone};  ///< The side whose door is open; kNone when shut.
  /// m by which an open door widens the footprint on its side. While a door is open, pose,
  /// length and width describe the whole footprint, door included (what contacts use).
  double door_extent{0.0};
};

/// The state of one signal as the lane that meets it sees it.
enum class SignalState : std::uint8_t { kOff, kRed, kYellow, kGreen };

/// A stop line of a signalised approach: where the ego must stop when the signal is red.
struct StopLine {
  std::string signal_id;     ///< Traffic-light (SUMO tls) id.
  int link_index{0};         ///< Index into the signal's state string.
  std::string lane_id;       ///< The approaching lane.
  Vec2 left;                 ///< Stop-line end on the lane's left edge, world frame.
  Vec2 right;                ///< Stop-line end on the lane's right edge.
  double lane_heading{0.0};  ///< rad, direction of travel at the line.
};

/// A new contact between the ego and another actor, reported on the tick it began.
struct ContactEvent {
  Tick tick{0};
  ActorId other;
  ActorKind other_kind{ActorKind::kVehicle};
  Vec2 position;  ///< Ego centre when the contact began, world frame.
};

}  // namespace loopbench
