// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace loopbench {

/// One camera of a rig, in CARLA's vehicle frame (x forward, y right, z up, metres; angles in
/// degrees), as Bench2Drive's sensor lists give them.
struct CameraSpec {
  std::string id;        ///< e.g. "CAM_FRONT".
  double x{0.0};         ///< m forward of the vehicle centre.
  double y{0.0};         ///< m to the right.
  double z{1.6};         ///< m up from the ground.
  double roll{0.0};      ///< degrees.
  double pitch{0.0};     ///< degrees, positive up.
  double yaw{0.0};       ///< degrees, positive to the right (clockwise seen from above).
  int width{1600};       ///< pixels.
  int height{900};       ///< pixels.
  double fov{70.0};      ///< horizontal field of view, degrees.
  bool depth{false};     ///< Also render depth (metres, float32).
  bool semantic{false};  ///< Also render semantic segmentation (CARLA's class ids).
};

/// What a planner asks the harness for on reset.
struct SensorRequest {
  std::vector<CameraSpec> cameras;
};

/// Bench2Drive's six-camera rig (reference/bench2drive-protocol.md section 6), 1600x900.
std::vector<CameraSpec> Bench2DriveCameraRig();

/// One rendered camera image. Pixel buffers are row-major, top row first.
struct CameraImage {
  std::string id;
  int width{0};
  int height{0};
  std::vector<std::uint8_t> bgra;      ///< width*height*4 bytes, as CARLA gives BGRA.
  std::vector<float> depth;            ///< width*height metres when requested, else empty.
  std::vector<std::uint8_t> semantic;  ///< width*height class ids when requested, else empty.
  /// Row-major 3x3 intrinsic matrix K (pixels).
  double intrinsics[9]{};
  /// Row-major 4x4 camera-to-ego transform in CARLA's vehicle frame.
  double extrinsics[16]{};
};

/// CARLA's carla.WeatherParameters as Bench2Drive's weather.xml gives them (percentages 0..100,
/// angles in degrees). The defaults are Bench2Drive's weather 0 (clear noon).
struct WeatherParameters {
  double cloudiness{5.0};              ///< %.
  double precipitation{0.0};           ///< %, rain intensity.
  double precipitation_deposits{0.0};  ///< %, puddles.
  double wetness{0.0};                 ///< %.
  double wind_intensity{10.0};         ///< %.
  double sun_azimuth_angle{-1.0};      ///< degrees.
  double sun_altitude_angle{90.0};     ///< degrees: > 15 day, 0..15 dusk, < 0 night.
  double fog_density{2.0};             ///< %.
};

}  // namespace loopbench
