// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// The GL-free parts of the cameras: rig checks, camera matrices, palette, weathers, light, sky.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <utility>

#include "loopbench/common/error.h"
#include "loopbench/render/camera_renderer.h"

#include "scene_geometry.h"

namespace loopbench::render {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

struct WeatherEntry {
  int id;
  WeatherParameters weather;
};

// Bench2Drive leaderboard/data/weather.xml (7ec25d1), the route_percentage="0" entry of each
// case (both entries are equal in every case): cloudiness, precipitation,
// precipitation_deposits, wetness, wind_intensity, sun_azimuth_angle, sun_altitude_angle,
// fog_density.
constexpr WeatherEntry kBench2DriveWeathers[] = {
    {0, {5.0, 0.0, 0.0, 0.0, 10.0, -1.0, 90.0, 2.0}},
    {1, {5.0, 0.0, 0.0, 0.0, 10.0, -1.0, 15.0, 2.0}},
    {2, {20.0, 30.0, 50.0, 0.0, 30.0, -1.0, 45.0, 3.0}},
    {3, {60.0, 60.0, 60.0, 0.0, 60.0, -1.0, 45.0, 3.0}},
    {5, {80.0, 0.0, 50.0, 20.0, 10.0, -1.0, 45.0, 3.0}},
    {6, {5.0, 0.0, 50.0, 0.0, 10.0, -1.0, 15.0, 10.0}},
    {7, {5.0, 0.0, 0.0, 0.0, 10.0, -1.0, 45.0, 2.0}},
    {8, {100.0, 100.0, 90.0, 0.0, 100.0, -1.0, 45.0, 7.0}},
    {9, {70.0, 60.0, 60.0, 0.0, 60.0, -1.0, 45.0, 50.0}},
    {10, {40.0, 100.0, 90.0, 0.0, 100.0, -1.0, 0.0, 7.0}},
    {11, {100.0, 60.0, 60.0, 0.0, 60.0, -1.0, 45.0, 50.0}},
    {12, {5.0, 0.0, 0.0, 0.0, 10.0, -1.0, 45.0, 50.0}},
    {13, {5.0, 0.0, 0.0, 0.0, 10.0, -1.0, 15.0, 50.0}},
    {14, {100.0, 100.0, 50.0, 50.0, 100.0, -1.0, 45.0, 10.0}},
    {15, {100.0, 50.0, 100.0, 80.0, 80.0, -1.0, 45.0, 10.0}},
    {18, {40.0, 0.0, 50.0, 0.0, 10.0, -1.0, 15.0, 2.0}},
    {19, {40.0, 0.0, 50.0, 0.0, 10.0, -1.0, -90.0, 2.0}},
    {20, {60.0, 30.0, 50.0, 60.0, 30.0, -1.0, -90.0, 3.0}},
    {21, {100.0, 100.0, 90.0, 100.0, 100.0, -1.0, -90.0, 3.0}},
    {22, {5.0, 0.0, 0.0, 0.0, 10.0, -1.0, -90.0, 60.0}},
    {23, {80.0, 60.0, 60.0, 80.0, 60.0, -1.0, -90.0, 60.0}},
    {25, {100.0, 100.0, 90.0, 100.0, 100.0, -1.0, -90.0, 100.0}},
    {26, {50.0, 0.0, 0.0, 0.0, 0.0, 0.0, 70.0, 0.0}},
};

// CARLA 0.9.14+ (LibCarla/source/carla/image/CityScapesPalette.h), as 0xRRGGBB.
constexpr std::uint32_t kPalette[] = {0x000000, 0x804080, 0xF423E8, 0x464646, 0x66669C, 0xBE9999,
                                      0x999999, 0xFAAA1E, 0xDCDC00, 0x6B8E23, 0x98FB98, 0x4682B4,
                                      0xDC143C, 0xFF0000, 0x00008E, 0x000046, 0x003C64, 0x005064,
                                      0x0000E6, 0x770B20, 0x6EBEA0, 0xAA7832, 0x375A50, 0x2D3C96,
                                      0x9DEA32, 0x510051, 0x966464, 0xE6968C, 0xB4A5B4};

[[noreturn]] void Refuse(const CameraSpec& camera, std::size_t index, const std::string& reason) {
  throw InputError("sensor request", "camera " + std::to_string(index) + " ('" + camera.id + "')",
                   reason);
}

using Colour = std::array<float, 3>;

Colour Mix(const Colour& a, const Colour& b, double t) {
  const auto f = static_cast<float>(std::clamp(t, 0.0, 1.0));
  return {a[0] + (b[0] - a[0]) * f, a[1] + (b[1] - a[1]) * f, a[2] + (b[2] - a[2]) * f};
}

Colour Times(const Colour& a, double s) {
  const auto f = static_cast<float>(s);
  return {a[0] * f, a[1] * f, a[2] * f};
}

double SmoothStep(double edge0, double edge1, double x) {
  const double t = std::clamp((x - edge0) / (edge1 - edge0), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

struct SkyColours {
  Colour zenith;
  Colour horizon;
  Colour sun;
  bool sun_visible{false};
};

SkyColours SkyFor(const WeatherParameters& weather) {
  const double altitude = weather.sun_altitude_angle;
  const double day = SmoothStep(-6.0, 20.0, altitude);
  const double dusk = std::clamp(1.0 - std::abs(altitude - 6.0) / 14.0, 0.0, 1.0);
  const double cloud = std::clamp(weather.cloudiness / 100.0, 0.0, 1.0);
  const double rain = std::clamp(weather.precipitation / 100.0, 0.0, 1.0);
  const Colour night_zenith{0.01f, 0.014f, 0.04f};
  const Colour night_horizon{0.045f, 0.05f, 0.085f};
  Colour zenith = Mix(night_zenith, {0.24f, 0.45f, 0.80f}, day);
  Colour horizon = Mix(night_horizon, {0.70f, 0.80f, 0.92f}, day);
  horizon = Mix(horizon, {0.98f, 0.62f, 0.38f}, 0.8 * dusk);
  zenith = Mix(zenith, {0.32f, 0.36f, 0.60f}, 0.6 * dusk);
  // Clouds grey the sky; rain darkens it.
  const double grey_level = (0.25 + 0.5 * day) * (1.0 - 0.35 * rain);
  const Colour grey{static_cast<float>(grey_level), static_cast<float>(grey_level * 1.02),
                    static_cast<float>(grey_level * 1.06)};
  zenith = Mix(zenith, grey, 0.85 * cloud);
  horizon = Mix(horizon, grey, 0.75 * cloud);
  // Fog pulls everything towards the horizon's haze.
  const double fog = std::clamp(weather.fog_density / 100.0, 0.0, 1.0);
  zenith = Mix(zenith, horizon, fog);
  SkyColours sky{zenith, horizon, Mix({1.0f, 0.55f, 0.3f}, {1.0f, 0.98f, 0.9f}, altitude / 30.0),
                 altitude > -2.0 && cloud < 0.8};
  return sky;
}

}  // namespace

std::uint32_t SemanticPaletteRgb(std::uint8_t id) {
  return id < std::size(kPalette) ? kPalette[id] : 0u;
}

Point3 TrafficLightLampPosition(const StopLine& line, SignalState state) {
  const Vec2 forward = UnitVector(line.lane_heading);
  const Vec2 right = -LeftNormal(forward);
  // The lamps sit on the housing's face towards the traffic, 0.17 m from the pole's axis.
  const Vec2 at = line.right + right * 1.0 - forward * 0.17;
  double z = 0.0;
  switch (state) {
    case SignalState::kRed:
      z = 3.9;
      break;
    case SignalState::kYellow:
      z = 3.6;
      break;
    case SignalState::kGreen:
    case SignalState::kOff:
      z = 3.3;
      break;
  }
  return {at.x, at.y, z};
}

std::optional<WeatherParameters> Bench2DriveWeather(int weather_id) {
  for (const WeatherEntry& entry : kBench2DriveWeathers) {
    if (entry.id == weather_id) return entry.weather;
  }
  return std::nullopt;
}

std::vector<int> Bench2DriveWeatherIds() {
  std::vector<int> ids;
  for (const WeatherEntry& entry : kBench2DriveWeathers) ids.push_back(entry.id);
  return ids;
}

void CheckRig(const std::vector<CameraSpec>& rig, const CameraRendererOptions& options) {
  if (rig.empty()) {
    throw InputError("sensor request", "cameras", "no camera requested");
  }
  if (static_cast<int>(rig.size()) > options.max_cameras) {
    throw InputError("sensor request", "cameras",
                     std::to_string(rig.size()) + " cameras requested, at most " +
                         std::to_string(options.max_cameras) + " allowed");
  }
  for (std::size_t i = 0; i < rig.size(); ++i) {
    const CameraSpec& camera = rig[i];
    if (camera.width <= 0 || camera.height <= 0) {
      Refuse(camera, i,
             "size " + std::to_string(camera.width) + "x" + std::to_string(camera.height) +
                 " must be positive");
    }
    if (camera.width > options.max_width || camera.height > options.max_height) {
      Refuse(camera, i,
             "size " + std::to_string(camera.width) + "x" + std::to_string(camera.height) +
                 " is above the limit " + std::to_string(options.max_width) + "x" +
                 std::to_string(options.max_height));
    }
    if (!(camera.fov > 0.0 && camera.fov < 180.0)) {
      Refuse(camera, i,
             "field of view " + std::to_string(camera.fov) + " degrees is outside (0, 180)");
    }
    for (const double v : {camera.x, camera.y, camera.z, camera.roll, camera.pitch, camera.yaw}) {
      if (!std::isfinite(v)) Refuse(camera, i, "pose is not finite");
    }
  }
}

void CameraIntrinsics(const CameraSpec& camera, double k[9]) {
  const double focal = camera.width / (2.0 * std::tan(0.5 * camera.fov * kDegree));
  const double values[9] = {focal, 0.0, 0.5 * camera.width, 0.0, focal, 0.5 * camera.height, 0.0,
                            0.0,   1.0};
  std::copy(std::begin(values), std::end(values), k);
}

void CameraExtrinsics(const CameraSpec& camera, double m[16]) {
  // carla.Transform.get_matrix() (LibCarla geom/Transform.h), vehicle frame x fwd, y right.
  const double cy = std::cos(camera.yaw * kDegree), sy = std::sin(camera.yaw * kDegree);
  const double cr = std::cos(camera.roll * kDegree), sr = std::sin(camera.roll * kDegree);
  const double cp = std::cos(camera.pitch * kDegree), sp = std::sin(camera.pitch * kDegree);
  const double values[16] = {cp * cy,
                             cy * sp * sr - sy * cr,
                             -cy * sp * cr - sy * sr,
                             camera.x,
                             cp * sy,
                             sy * sp * sr + cy * cr,
                             -sy * sp * cr + cy * sr,
                             camera.y,
                             sp,
                             -cp * sr,
                             cp * cr,
                             camera.z,
                             0.0,
                             0.0,
                             0.0,
                             1.0};
  std::copy(std::begin(values), std::end(values), m);
}

namespace detail {

Lighting LightingFor(const WeatherParameters& weather) {
  Lighting light;
  const double altitude = weather.sun_altitude_angle;
  const double day = SmoothStep(-6.0, 20.0, altitude);
  const double cloud = std::clamp(weather.cloudiness / 100.0, 0.0, 1.0);
  const double rain = std::clamp(weather.precipitation / 100.0, 0.0, 1.0);
  const double fog = std::clamp(weather.fog_density / 100.0, 0.0, 1.0);
  const double elevation = std::max(altitude, 0.0) * kDegree;
  const double azimuth = weather.sun_azimuth_angle * kDegree;
  light.sun_direction = {static_cast<float>(std::cos(elevation) * std::cos(azimuth)),
                         static_cast<float>(std::cos(elevation) * std::sin(azimuth)),
                         static_cast<float>(std::sin(elevation))};
  const SkyColours sky = SkyFor(weather);
  const double sun_strength = 0.72 * std::clamp(std::sin(elevation) * 2.5, 0.0, 1.0) *
                              (1.0 - 0.75 * cloud) * (1.0 - 0.3 * rain);
  light.sun_colour = Times(sky.sun, sun_strength);
  const Colour night_ambient{0.10f, 0.105f, 0.14f};
  const Colour day_ambient{0.40f, 0.42f, 0.46f};
  light.ambient =
      Times(Mix(night_ambient, day_ambient, day), (1.0 + 0.25 * cloud) * (1.0 - 0.3 * rain));
  light.fog_colour = Mix(sky.horizon, Times(sky.horizon, 0.9), fog);
  light.sky_reflection = sky.horizon;
  light.fog_density = static_cast<float>(0.0008 + std::pow(fog, 1.2) * 0.045 + 0.004 * rain);
  light.night = static_cast<float>(1.0 - day);
  light.wetness =
      static_cast<float>(std::clamp(std::max({weather.wetness, 0.6 * weather.precipitation_deposits,
                                              0.8 * weather.precipitation}) /
                                        100.0,
                                    0.0, 1.0));
  return light;
}

void BuildSky(const WeatherParameters& weather, Point3 centre, std::vector<Vertex>& out) {
  const SkyColours sky = SkyFor(weather);
  const std::size_t start = out.size();
  constexpr int kSegments = 48;
  constexpr double kRadius = 800.0;
  // From just below the horizon up: lower down the ground hides the dome everywhere, and what
  // it would not hide shows the clear colour (the fog colour), so its pixels are not spent.
  const double rings[] = {-3.0, 0.0, 4.0, 12.0, 25.0, 45.0, 70.0, 90.0};
  auto colour_at = [&](double elevation) {
    if (elevation <= 0.0) return Times(sky.horizon, 0.85);
    return Mix(sky.horizon, sky.zenith, std::pow(std::sin(elevation * kDegree), 0.6));
  };
  auto vertex = [&](double azimuth, double elevation, const Colour& c) {
    const double a = azimuth * kDegree;
    const double e = elevation * kDegree;
    auto byte = [](float v) {
      return static_cast<std::uint8_t>(std::clamp(std::lround(v * 255.0f), 0L, 255L));
    };
    out.push_back({static_cast<float>(centre.x + kRadius * std::cos(e) * std::cos(a)),
                   static_cast<float>(centre.y + kRadius * std::cos(e) * std::sin(a)),
                   static_cast<float>(centre.z + kRadius * std::sin(e)), 0.0f, 0.0f, 1.0f,
                   byte(c[0]), byte(c[1]), byte(c[2]), static_cast<std::uint8_t>(Shading::kSky),
                   static_cast<std::uint8_t>(SemanticClass::kSky), Detail::kAny, 0, 0});
  };
  for (std::size_t r = 1; r < std::size(rings); ++r) {
    const double e0 = rings[r - 1];
    const double e1 = rings[r];
    for (int s = 0; s < kSegments; ++s) {
      const double a0 = 360.0 * s / kSegments;
      const double a1 = 360.0 * (s + 1) / kSegments;
      const Colour c0 = colour_at(e0);
      const Colour c1 = colour_at(e1);
      vertex(a0, e0, c0);
      vertex(a1, e0, c0);
      vertex(a1, e1, c1);
      vertex(a0, e0, c0);
      vertex(a1, e1, c1);
      vertex(a0, e1, c1);
    }
  }
  LOOPBENCH_DEMAND(out.size() - start == kSkyDomeVertices);
  if (sky.sun_visible) {
    const double sun_elevation = std::max(weather.sun_altitude_angle, 1.5);
    const double sun_azimuth = weather.sun_azimuth_angle;
    constexpr double kSunRadius = 1.6;  // degrees
    for (int s = 0; s < 12; ++s) {
      const double t0 = 2.0 * std::numbers::pi * s / 12.0;
      const double t1 = 2.0 * std::numbers::pi * (s + 1) / 12.0;
      // Near the zenith the azimuth spread must grow to keep the disc round.
      const double spread = 1.0 / std::max(std::cos(sun_elevation * kDegree), 0.05);
      vertex(sun_azimuth, sun_elevation, sky.sun);
      vertex(sun_azimuth + kSunRadius * spread * std::cos(t0),
             std::min(sun_elevation + kSunRadius * std::sin(t0), 90.0), sky.sun);
      vertex(sun_azimuth + kSunRadius * spread * std::cos(t1),
             std::min(sun_elevation + kSunRadius * std::sin(t1), 90.0), sky.sun);
    }
  }
}

}  // namespace detail
}  // namespace loopbench::render
