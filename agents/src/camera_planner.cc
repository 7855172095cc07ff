// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include "camera_planner.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "route_following.h"

namespace loopbench::agents {

namespace {

constexpr double kLaneWidth = 3.5;      // m, the lane width assumed from the road's edge.
constexpr double kCameraForward = 0.8;  // m, CAM_FRONT ahead of the vehicle centre.
constexpr double kCameraHeight = 1.6;   // m.
constexpr double kCameraFov = 70.0;     // degrees.
constexpr double kMaxRange = 60.0;      // m looked ahead for the free distance.
constexpr double kCruiseSpeed = 8.0;    // m/s.
constexpr double kTurnSpeed = 4.0;      // m/s at turn commands.
constexpr int kColumnStep = 4;          // pixels between the columns sampled.

/// Road: grey asphalt or a lane marking (white, yellow).
bool IsRoad(const std::uint8_t* bgra) {
  const int b = bgra[0], g = bgra[1], r = bgra[2];
  const int high = std::max({b, g, r}), low = std::min({b, g, r});
  const int mean = (b + g + r) / 3;
  if (high - low < 28 && mean >= 30 && mean <= 235) return true;
  return r > 150 && g > 120 && b < 100;  // yellow marking
}

struct Geometry {
  double f, cx, cy, height;
};

Geometry ReadGeometry(const CameraImage& image, double height, double fov) {
  Geometry geometry{};
  if (image.intrinsics[0] > 0.0) {
    geometry.f = image.intrinsics[0];
    geometry.cx = image.intrinsics[2];
    geometry.cy = image.intrinsics[5];
  } else {
    geometry.f = image.width / 2.0 / std::tan(fov * std::numbers::pi / 360.0);
    geometry.cx = image.width / 2.0;
    geometry.cy = image.height / 2.0;
  }
  geometry.height =
      image.extrinsics[15] == 1.0 && image.extrinsics[11] > 0.0 ? image.extrinsics[11] : height;
  return geometry;
}

}  // namespace

RoadEstimate CameraLanePlanner::Analyse(const CameraImage& image, double height, double fov) {
  RoadEstimate estimate;
  const int w = image.width, h = image.height;
  if (w <= 0 || h <= 0 || image.bgra.size() < static_cast<size_t>(w) * h * 4) return estimate;
  const Geometry g = ReadGeometry(image, height, fov);
  const auto pixel = [&](int u, int v) {
    return image.bgra.data() + (static_cast<size_t>(v) * w + u) * 4;
  };
  const auto row_at = [&](double distance) {
    return static_cast<int>(std::lround(g.cy + g.height * g.f / distance));
  };
  const int centre = std::clamp(static_cast<int>(std::lround(g.cx)), 0, w - 1);

  // Free distance: walk up the centre column band until it stops being road.
  estimate.free_distance = kMaxRange;
  const int bottom = h - 1;
  for (int v = bottom; v > static_cast<int>(g.cy) + 1; v -= 2) {
    const double distance = g.height * g.f / (v - g.cy);
    if (distance > kMaxRange) break;
    const double half_width_px = 1.0 * g.f / distance;  // the ego's half width, about 1 m
    int blocked = 0, total = 0;
    for (int u = static_cast<int>(centre - half_width_px); u <= centre + half_width_px;
         u += kColumnStep) {
      if (u < 0 || u >= w) continue;
      ++total;
      if (!IsRoad(pixel(u, v))) ++blocked;
    }
    if (total > 0 && blocked * 3 > total) {
      estimate.free_distance = distance;
      break;
    }
  }

  // Lane centre: half a lane in from the road's right edge, measured on a few rows.
  double offset_sum = 0.0, lookahead_sum = 0.0;
  int rows = 0;
  for (const double distance : {6.0, 8.0, 10.0, 12.0}) {
    const int v = row_at(distance);
    if (v < 0 || v >= h || distance > estimate.free_distance) continue;
    // The road run through the centre column; small gaps (markings, noise) are bridged.
    int seed = -1;
    for (int d = 0; d < w / 2 && seed < 0; d += kColumnStep) {
      if (centre + d < w && IsRoad(pixel(centre + d, v)))
        seed = centre + d;
      else if (centre - d >= 0 && IsRoad(pixel(centre - d, v)))
        seed = centre - d;
    }
    if (seed < 0) continue;
    const auto edge = [&](int direction) {
      int last = seed, gap = 0;
      for (int u = seed; u >= 0 && u < w; u += direction * kColumnStep) {
        if (IsRoad(pixel(u, v))) {
          last = u;
          gap = 0;
        } else if (++gap > 3) {
          break;
        }
      }
      return last;
    };
    const double right = (edge(+1) - g.cx) * distance / g.f;
    const double left = (edge(-1) - g.cx) * distance / g.f;
    const double lane_centre =
        right - left > 1.6 * kLaneWidth ? right - kLaneWidth / 2.0 : (left + right) / 2.0;
    offset_sum += lane_centre;
    lookahead_sum += distance;
    ++rows;
  }
  if (rows == 0) return estimate;
  estimate.found = true;
  estimate.lateral_offset = offset_sum / rows;
  estimate.lookahead = lookahead_sum / rows;
  return estimate;
}

void CameraLanePlanner::Reset(std::uint64_t /*seed*/) { last_steer_ = 0.0; }

SensorRequest CameraLanePlanner::sensors() const {
  SensorRequest request;
  CameraSpec front = Bench2DriveCameraRig().front();
  request.cameras.push_back(front);
  return request;
}

VehicleControl CameraLanePlanner::Step(const Observation& observation) {
  if (observation.cameras.empty() || observation.cameras.front() == nullptr) {
    throw std::runtime_error(
        "camera-lane reads CAM_FRONT but the observation has no camera image (does this "
        "build render cameras?)");
  }
  const RoadEstimate road = Analyse(*observation.cameras.front(), kCameraHeight, kCameraFov);
  const double speed = observation.speed;
  const bool turning =
      observation.command == RoadOption::kLeft || observation.command == RoadOption::kRight;
  const Vec2 target = TargetPointInEgoFrame(observation);  // x right, y forward

  // Pure pursuit from the rear axle towards the chosen point (x right, y forward).
  const double rear_to_camera = kWheelbase / 2.0 + kCameraForward;
  Vec2 aim{0.0, 1.0};
  if (turning && target.y > 0.0 && Norm(target) < 25.0) {
    aim = {target.x, target.y + kWheelbase / 2.0};
  } else if (road.found) {
    aim = {road.lateral_offset, road.lookahead + rear_to_camera};
  }
  const double curvature = 2.0 * aim.x / std::max(Dot(aim, aim), 1e-6);  // positive right
  double steer = std::clamp(std::atan(kWheelbase * curvature) / kMaxSteerAngle, -1.0, 1.0);
  // A little smoothing against frame-to-frame jitter of the edge estimate.
  steer = 0.7 * steer + 0.3 * last_steer_;
  last_steer_ = steer;

  double desired = turning ? kTurnSpeed : kCruiseSpeed;
  if (!road.found) desired = 0.0;
  // Stop about 6 m short of whatever ends the road ahead, braking at up to 3 m/s^2.
  const double room = std::max(road.free_distance + kCameraForward - 6.0, 0.0);
  desired = std::min(desired, std::sqrt(2.0 * 3.0 * room));
  VehicleControl control =
      AccelerationToControl(std::clamp(1.5 * (desired - speed), -kMaxBraking, 2.0), speed);
  if (desired < 0.1 && speed < 0.5) control.brake = 1.0;
  control.steer = steer;
  return control;
}

}  // namespace loopbench::agents
