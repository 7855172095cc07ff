// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <stdexcept>
#include <string>

#include "loopbench/common/camera.h"
#include "loopbench/common/vec2.h"
#include "loopbench/common/world_view.h"

namespace loopbench::agents {

/// Where the world frame's origin lies on the Earth. The world frame is x east, y north
/// (metres); GNSS readings come from it by CARLA's own transform (`_location_to_gps` in
/// leaderboard's route_manipulation.py: a Mercator projection scaled at the reference
/// latitude), so a planner's GNSS-to-metres code written for CARLA works unchanged. CARLA's
/// towns use the reference (0, 0), and so does every built-in town.
struct GeoReference {
  double latitude{0.0};   ///< degrees.
  double longitude{0.0};  ///< degrees.
};

/// CARLA's `sensor.other.gnss`: [lat, lon, alt] in degrees, degrees, metres.
struct GnssReading {
  double latitude{0.0};
  double longitude{0.0};
  double altitude{0.0};
};

/// CARLA's `sensor.other.imu`, in CARLA's vehicle frame (x forward, y right, z up; rotations
/// positive clockwise seen from above, as in CARLA's left-handed frame).
struct ImuReading {
  double accelerometer[3]{0.0, 0.0, 9.81};  ///< m/s^2, gravity included (z reads +9.81 at rest).
  double gyroscope[3]{0.0, 0.0, 0.0};       ///< rad/s; z positive turning right.
  double compass{0.0};                      ///< rad in [0, 2 pi): 0 facing north, pi/2 facing east.
};

/// The world position (x east, y north, metres) as CARLA's GNSS would read it.
GnssReading ToGnss(Vec2 position, const GeoReference& reference = {});
/// The inverse of ToGnss.
Vec2 FromGnss(const GnssReading& reading, const GeoReference& reference = {});

/// The IMU reading of an ego state (the IMU sits on the vehicle's centre line; the lever arm
/// is ignored, as planners do).
ImuReading ToImu(const EgoState& ego);

/// Checks a planner's sensor request against Bench2Drive's SENSORS-track limits (at most 8
/// cameras, unique non-empty ids, 1 to 4096 pixels a side, field of view in (0, 180)).
/// @throws SensorRequestError naming the camera and the problem.
void ValidateSensorRequest(const SensorRequest& request);

/// A planner asked for sensors that cannot be given: Bench2Drive's "Failed - Agent's sensors
/// were invalid".
class SensorRequestError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace loopbench::agents
