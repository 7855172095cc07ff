// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include "loopbench/agents/sensors.h"

#include <cmath>
#include <numbers>
#include <set>

#include "loopbench/agents/observation.h"

namespace loopbench::agents {

namespace {
constexpr double kEarthRadius = 6378137.0;  // m, CARLA's EARTH_RADIUS_EQUA.
constexpr double kPi = std::numbers::pi;
constexpr double kGravity = 9.81;  // m/s^2.
}  // namespace

// CARLA's _location_to_gps, with CARLA's y (south) = -our y (north).
GnssReading ToGnss(Vec2 position, const GeoReference& reference) {
  const double scale = std::cos(reference.latitude * kPi / 180.0);
  double mx = scale * reference.longitude * kPi * kEarthRadius / 180.0;
  double my = scale * kEarthRadius * std::log(std::tan((90.0 + reference.latitude) * kPi / 360.0));
  mx += position.x;
  my += position.y;
  GnssReading reading;
  reading.longitude = mx * 180.0 / (kPi * kEarthRadius * scale);
  reading.latitude = 360.0 * std::atan(std::exp(my / (kEarthRadius * scale))) / kPi - 90.0;
  return reading;
}

Vec2 FromGnss(const GnssReading& reading, const GeoReference& reference) {
  const double scale = std::cos(reference.latitude * kPi / 180.0);
  const double mx0 = scale * reference.longitude * kPi * kEarthRadius / 180.0;
  const double my0 =
      scale * kEarthRadius * std::log(std::tan((90.0 + reference.latitude) * kPi / 360.0));
  const double mx = reading.longitude * kPi * kEarthRadius * scale / 180.0;
  const double my =
      scale * kEarthRadius * std::log(std::tan((90.0 + reading.latitude) * kPi / 360.0));
  return {mx - mx0, my - my0};
}

ImuReading ToImu(const EgoState& ego) {
  ImuReading imu;
  const Vec2 forward = ego.pose.Forward();
  const Vec2 left = ego.pose.Left();
  imu.accelerometer[0] = Dot(ego.acceleration, forward);
  imu.accelerometer[1] = -Dot(ego.acceleration, left);  // CARLA's y points right.
  imu.accelerometer[2] = kGravity;
  imu.gyroscope[2] = -ego.yaw_rate;  // CARLA's yaw is clockwise from above.
  // Heading is counter-clockwise from east; the compass is clockwise from north.
  double compass = std::fmod(kPi / 2.0 - ego.pose.heading, 2.0 * kPi);
  if (compass < 0.0) compass += 2.0 * kPi;
  imu.compass = compass;
  return imu;
}

void ValidateSensorRequest(const SensorRequest& request) {
  constexpr size_t kMaxCameras = 8;
  if (request.cameras.size() > kMaxCameras) {
    throw SensorRequestError("the planner asked for " + std::to_string(request.cameras.size()) +
                             " cameras; Bench2Drive's SENSORS track allows at most 8");
  }
  std::set<std::string> ids;
  for (const CameraSpec& camera : request.cameras) {
    const std::string name = camera.id.empty() ? std::string("(unnamed)") : camera.id;
    const auto fail = [&](const std::string& what) {
      throw SensorRequestError("camera " + name + ": " + what);
    };
    if (camera.id.empty()) fail("has no id");
    if (!ids.insert(camera.id).second) fail("id used twice");
    if (camera.width < 1 || camera.width > 4096 || camera.height < 1 || camera.height > 4096) {
      fail("size " + std::to_string(camera.width) + "x" + std::to_string(camera.height) +
           " is outside 1..4096 pixels a side");
    }
    if (!(camera.fov > 0.0 && camera.fov < 180.0)) {
      fail("field of view " + std::to_string(camera.fov) + " is outside (0, 180) degrees");
    }
    for (const double v : {camera.x, camera.y, camera.z, camera.roll, camera.pitch, camera.yaw}) {
      if (!std::isfinite(v)) fail("has a non-finite pose value");
    }
    if (std::hypot(camera.x, camera.y, camera.z) > 100.0) {
      fail("is more than 100 m from the vehicle (Bench2Drive's limit with SAVE_PATH)");
    }
  }
}

void FillEgoSensors(Observation& observation, const GeoReference& reference) {
  observation.imu = ToImu(observation.ego);
  observation.gnss = ToGnss(observation.ego.pose.position, reference);
  observation.speed = observation.ego.forward_speed();
}

Vec2 TargetPointInEgoFrame(const Observation& observation) {
  const Vec2 local = observation.ego.pose.ToLocal(observation.target_point);
  return {-local.y, local.x};
}

int CommandIndex(RoadOption command) {
  int value = static_cast<int>(command);
  if (value < 0) value = 4;
  return value - 1;
}

}  // namespace loopbench::agents
