// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "loopbench/common/camera.h"
#include "loopbench/common/pose2.h"
#include "loopbench/common/world_view.h"
#include "loopbench/routes/road_network.h"

namespace loopbench::render {

/// A point in the world frame with height: x east, y north, z up, metres.
struct Point3 {
  double x{0.0};
  double y{0.0};
  double z{0.0};
};

/// CARLA 0.9.14+ semantic classes (the ids CARLA's semantic camera writes in its red channel).
enum class SemanticClass : std::uint8_t {
  kUnlabeled = 0,
  kRoad = 1,
  kSidewalk = 2,
  kBuilding = 3,
  kWall = 4,
  kFence = 5,
  kPole = 6,
  kTrafficLight = 7,
  kTrafficSign = 8,
  kVegetation = 9,
  kTerrain = 10,
  kSky = 11,
  kPedestrian = 12,
  kRider = 13,
  kCar = 14,
  kTruck = 15,
  kBus = 16,
  kTrain = 17,
  kMotorcycle = 18,
  kBicycle = 19,
  kStatic = 20,
  kDynamic = 21,
  kOther = 22,
  kWater = 23,
  kRoadLine = 24,
  kGround = 25,
  kBridge = 26,
  kRailTrack = 27,
  kGuardRail = 28,
};

/// CARLA's CityScapes palette colour of a semantic id as {r, g, b}; ids above 28 give black.
std::uint32_t SemanticPaletteRgb(std::uint8_t id);

/// Objects that are not actors: what scenarios place by the road.
enum class PropKind : std::uint8_t { kCone, kBarrier, kStopSign, kWarningSign, kWall };

/// A static prop. Cones, barriers and walls stand on the ground with their footprint centred on
/// `pose`; signs are a pole at `pose` whose face looks along `pose.heading`.
struct SceneProp {
  PropKind kind{PropKind::kCone};
  Pose2 pose;
  double length{0.4};  ///< m, along the heading.
  double width{0.4};   ///< m.
  double height{0.7};  ///< m.
};

/// Everything one frame of the cameras shows, in the world frame. The ego itself is not drawn.
struct SceneSnapshot {
  EgoState ego;
  /// Vehicles by size: length > 7 m a bus or truck, length < 2.5 m a bicycle with its rider,
  /// else a car. Pedestrians as people, static actors as barriers (or cones when small).
  std::vector<ActorView> actors;
  /// One traffic light stands at the right end of each lane's first stop line.
  std::vector<StopLine> stop_lines;
  /// signals[i] is the state of stop_lines[i]; missing entries count as SignalState::kOff.
  std::vector<SignalState> signals;
  std::vector<SceneProp> props;
  WeatherParameters weather;
  /// Tick number; only moves the rain streaks.
  std::uint64_t frame{0};
};

/// Limits a rig is checked against.
struct CameraRendererOptions {
  std::uint64_t seed{0};            ///< Town seed: placement of buildings, trees and lamps.
  int max_cameras{8};               ///< Bench2Drive's SENSORS track allows 8 RGB cameras.
  int max_width{4096};              ///< pixels.
  int max_height{4096};             ///< pixels.
  double max_view_distance{400.0};  ///< m; geometry farther than this is not drawn.
  double detail_distance{120.0};    ///< m; windows and street lamps farther are not drawn.
  /// Skip, per camera, the tiles and objects that nearer building walls hide (conservative:
  /// the pictures are the same byte for byte; off only to check that or to measure it).
  bool occlusion_culling{true};
};

/// Where the lamp of `state` (kRed, kYellow or kGreen) of the traffic light at `line` is: the
/// head stands 1 m right of the line's right end, its lamps 3.9 m (red), 3.6 m (yellow) and
/// 3.3 m (green) up, facing traffic.
Point3 TrafficLightLampPosition(const StopLine& line, SignalState state);

/// Bench2Drive's weathers (leaderboard/data/weather.xml, ids 0 to 26 with gaps), the
/// route-start entry of each; nullopt for an id it does not have.
std::optional<WeatherParameters> Bench2DriveWeather(int weather_id);
/// The ids Bench2DriveWeather knows, ascending.
std::vector<int> Bench2DriveWeatherIds();

/// Checks a rig against the options.
/// @throws InputError (file "sensor request", place the camera) when a camera has zero or
/// negative size, a size above the limits, a field of view outside (0, 180) degrees, a
/// non-finite pose, or when the rig is empty or has more than max_cameras cameras.
void CheckRig(const std::vector<CameraSpec>& rig, const CameraRendererOptions& options = {});

/// Renders camera images of a road network and a snapshot of the world with OSMesa (Mesa's
/// llvmpipe, on the CPU). The static scene (roads, markings, sidewalks, junctions, buildings,
/// trees, lamps) is built once into vertex buffers; each Render draws, per camera, only the
/// parts inside its view. Deterministic: the same snapshot and rig give the same bytes.
/// Not thread-safe; one renderer per thread.
class CameraRenderer {
 public:
  /// Builds the static scene. Keeps no reference to `network`.
  /// @throws std::runtime_error saying so when OSMesa cannot create a GL context.
  explicit CameraRenderer(const routes::RoadNetwork& network,
                          const CameraRendererOptions& options = {});
  ~CameraRenderer();
  CameraRenderer(const CameraRenderer&) = delete;
  CameraRenderer& operator=(const CameraRenderer&) = delete;

  /// Checks and keeps the rig the one-argument Render uses (CheckRig's errors).
  void SetRig(const std::vector<CameraSpec>& rig);
  const std::vector<CameraSpec>& rig() const;

  /// One image per camera of the kept rig, in rig order.
  std::vector<CameraImage> Render(const SceneSnapshot& snapshot);
  /// One image per camera of `rig`, in its order (checked first, as SetRig does).
  std::vector<CameraImage> Render(const SceneSnapshot& snapshot,
                                  const std::vector<CameraSpec>& rig);

  /// As above, into `images`, reusing their buffers (no allocation when the rig is unchanged).
  void Render(const SceneSnapshot& snapshot, const std::vector<CameraSpec>& rig,
              std::vector<CameraImage>& images);
  /// As above, but camera c's BGRA pixels are read back straight into `bgra[c]` (one span per
  /// camera, at least width*height*4 bytes each; e.g. a planner's shared memory) instead of
  /// into images[c].bgra, which is left empty: no copy. Ids, sizes, K, extrinsics, depth and
  /// semantic as above. @throws InputError as Render.
  void RenderInto(const SceneSnapshot& snapshot, const std::vector<CameraSpec>& rig,
                  std::span<const std::span<std::byte>> bgra, std::vector<CameraImage>& images);

  /// The floor for speed comparisons: clears each camera's viewport and reads it back exactly
  /// as Render does, drawing nothing.
  std::vector<CameraImage> RenderClearOnly(const std::vector<CameraSpec>& rig);
  /// As above, reusing the buffers of `images`.
  void RenderClearOnly(const std::vector<CameraSpec>& rig, std::vector<CameraImage>& images);

  /// The bound of one shaded layer, for speed comparisons: as RenderClearOnly, then one flat
  /// quad over each whole viewport (two triangles) drawn with Render's shader program, depth
  /// test and depth writes, and read back as Render does: what llvmpipe costs when every pixel
  /// is shaded exactly once.
  void RenderFlatLayer(const std::vector<CameraSpec>& rig, std::vector<CameraImage>& images);

  /// Triangles in the static scene's vertex buffers.
  std::size_t static_triangle_count() const;

  /// Triangles the last Render or RenderInto submitted, summed over its cameras (sky and
  /// rain included).
  std::size_t drawn_triangle_count() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Camera intrinsics as CARLA builds them: focal length W / (2 tan(fov / 2)) in both axes,
/// principal point at (W / 2, H / 2). Row-major 3x3.
void CameraIntrinsics(const CameraSpec& camera, double k[9]);
/// Camera-to-ego transform in CARLA's vehicle frame, as carla.Transform.get_matrix() gives it.
/// Row-major 4x4.
void CameraExtrinsics(const CameraSpec& camera, double m[16]);

}  // namespace loopbench::render
