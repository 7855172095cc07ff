// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// The six Bench2Drive cameras on one core: a busy urban frame against a bare clear and read-back
// of the same viewports (the floor), measured in the same run.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <memory>
#include <numbers>
#include <vector>

#include <benchmark/benchmark.h>

#include "loopbench/common/random.h"
#include "loopbench/render/camera_renderer.h"
#include "loopbench/routes/road_network.h"
#include "loopbench/routes/towns.h"

namespace loopbench {
namespace {

constexpr double kHalfPi = 0.5 * std::numbers::pi;

const routes::RoadNetwork& Town() {
  static const routes::RoadNetwork network =
      routes::RoadNetwork::Load(routes::ResolveTown("town01_grid"));
  return network;
}

render::CameraRenderer& Renderer(bool occlusion_culling = true) {
  // llvmpipe reads its thread count when the first context is made; one core unless the
  // caller says otherwise.
  static const std::unique_ptr<render::CameraRenderer> renderer = [] {
    setenv("LP_NUM_THREADS", "1", 0);
    return std::make_unique<render::CameraRenderer>(Town());
  }();
  if (occlusion_culling) return *renderer;
  // The same town drawing everything in view: what occlusion culling saves, in the same run.
  static const std::unique_ptr<render::CameraRenderer> unculled = [] {
    setenv("LP_NUM_THREADS", "1", 0);
    return std::make_unique<render::CameraRenderer>(
        Town(), render::CameraRendererOptions{.occlusion_culling = false});
  }();
  return *unculled;
}

// The ego 25 m before the signalised junction c, northbound, in traffic: 40 vehicles (cars,
// a bus, trucks, bicycles) on the four approaches, 16 pedestrians on the sidewalks, cones, a
// sign and every signal of c.
render::SceneSnapshot BusyJunction() {
  render::SceneSnapshot snapshot;
  snapshot.ego.pose = {{205.25, 164.0}, kHalfPi};
  RandomStream random(2026);
  std::uint32_t id = 1;
  // (lane centre x or y, heading) of the eight approach and exit lanes around c.
  struct Lane {
    bool along_y;
    double offset;
    double heading;
  };
  const Lane lanes[] = {{true, 205.25, kHalfPi},
                        {true, 201.75, kHalfPi},
                        {true, 194.75, -kHalfPi},
                        {true, 198.25, -kHalfPi},
                        {false, 194.75, 0.0},
                        {false, 198.25, 0.0},
                        {false, 205.25, std::numbers::pi},
                        {false, 201.75, std::numbers::pi}};
  for (int i = 0; i < 40; ++i) {
    const Lane& lane = lanes[i % 8];
    const double along =
        200.0 + (i / 8 % 2 == 0 ? -1.0 : 1.0) * (14.0 + 9.0 * (i / 16) + random.Uniform(0.0, 4.0));
    const Vec2 at = lane.along_y ? Vec2{lane.offset, along} : Vec2{along, lane.offset};
    // None where the ego stands (one of the 40 used to sit on it, filling CAM_FRONT's lower half).
    if (Distance(at, snapshot.ego.pose.position) < 8.0) continue;
    ActorView actor;
    actor.id = {id++};
    actor.kind = ActorKind::kVehicle;
    actor.pose = {at, lane.heading};
    if (i % 13 == 5) {
      actor.length = 12.0;
      actor.width = 2.5;
    } else if (i % 11 == 3) {
      actor.length = 8.0;
      actor.width = 2.4;
    } else if (i % 9 == 7) {
      actor.length = 1.8;
      actor.width = 0.6;
    }
    actor.velocity = UnitVector(lane.heading) * random.Uniform(0.0, 8.0);
    snapshot.actors.push_back(actor);
  }
  for (int i = 0; i < 16; ++i) {
    ActorView person;
    person.id = {id++};
    person.kind = ActorKind::kPedestrian;
    const double side = i % 2 == 0 ? 208.2 : 191.8;
    person.pose = {{side, 150.0 + 5.0 * i}, i % 3 == 0 ? -kHalfPi : kHalfPi};
    snapshot.actors.push_back(person);
  }
  for (int i = 0; i < 6; ++i) {
    snapshot.props.push_back({render::PropKind::kCone, {{203.5, 170.0 + 1.5 * i}, 0.0}});
  }
  snapshot.props.push_back({render::PropKind::kStopSign, {{208.0, 140.0}, -kHalfPi}});
  snapshot.stop_lines = Town().StopLines();
  for (const StopLine& line : snapshot.stop_lines) {
    snapshot.signals.push_back(std::abs(std::cos(line.lane_heading)) < 0.5 ? SignalState::kRed
                                                                           : SignalState::kGreen);
  }
  return snapshot;
}

std::vector<CameraSpec> Rig(int width, int height, bool extras) {
  std::vector<CameraSpec> rig = Bench2DriveCameraRig();
  for (CameraSpec& camera : rig) {
    camera.width = width;
    camera.height = height;
    camera.depth = extras;
    camera.semantic = extras;
  }
  return rig;
}

// Median process CPU time (both llvmpipe threads, as the benchmark itself measures) of `runs`
// calls, ms: on a shared machine wall time would count other people's work.
double MillisecondsPer(int runs, auto&& work) {
  std::vector<double> times;
  for (int i = 0; i < runs; ++i) {
    const std::clock_t start = std::clock();
    work();
    times.push_back(1000.0 * static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC);
  }
  std::sort(times.begin(), times.end());
  return times[times.size() / 2];
}

// One six-view frame set. Counters: the floor (median process CPU time of 15 bare clears with
// read-back just before the timed loop) and the ratio to it of the median of 9 frame sets; the
// bound of one shaded layer (15 clears, each followed by one flat quad over every viewport, and
// read-back) and its own ratio to the floor, which no frame that shows every pixel can beat.
void SixViews(benchmark::State& state, bool extras, bool night = false, bool culling = true) {
  render::CameraRenderer& renderer = Renderer(culling);
  const std::vector<CameraSpec> rig =
      Rig(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)), extras);
  render::SceneSnapshot snapshot = BusyJunction();
  // Bench2Drive's weather 19 (clear night): headlight and street-lamp pools drawn.
  if (night) snapshot.weather = *render::Bench2DriveWeather(19);
  // Images are reused across frames, as a runner does (Render's buffer-reusing overload).
  std::vector<CameraImage> images;
  renderer.Render(snapshot, rig, images);  // warm: buffers, shaders
  std::vector<CameraImage> cleared;
  renderer.RenderClearOnly(rig, cleared);
  const double floor_ms = MillisecondsPer(15, [&] { renderer.RenderClearOnly(rig, cleared); });
  renderer.RenderFlatLayer(rig, cleared);
  const double layer_ms = MillisecondsPer(15, [&] { renderer.RenderFlatLayer(rig, cleared); });
  const double frame_ms = MillisecondsPer(9, [&] { renderer.Render(snapshot, rig, images); });
  for (auto _ : state) {
    renderer.Render(snapshot, rig, images);
    benchmark::DoNotOptimize(images.data());
  }
  state.counters["floor_ms"] = floor_ms;
  state.counters["ratio_to_floor"] = frame_ms / floor_ms;
  state.counters["one_layer_ms"] = layer_ms;
  state.counters["one_layer_ratio"] = layer_ms / floor_ms;
  state.counters["triangles"] = static_cast<double>(renderer.drawn_triangle_count());
}

void BM_SixViews(benchmark::State& state) { SixViews(state, false); }
BENCHMARK(BM_SixViews)
    ->Args({1600, 900})
    ->Args({800, 450})
    ->MeasureProcessCPUTime()
    ->Unit(benchmark::kMillisecond);

// Occlusion culling off (CameraRendererOptions::occlusion_culling): the same pictures.
void BM_SixViewsNoOcclusionCulling(benchmark::State& state) {
  SixViews(state, false, false, false);
}
BENCHMARK(BM_SixViewsNoOcclusionCulling)
    ->Args({1600, 900})
    ->Args({800, 450})
    ->MeasureProcessCPUTime()
    ->Unit(benchmark::kMillisecond);

void BM_SixViewsDepthSemantic(benchmark::State& state) { SixViews(state, true); }
BENCHMARK(BM_SixViewsDepthSemantic)
    ->Args({1600, 900})
    ->MeasureProcessCPUTime()
    ->Unit(benchmark::kMillisecond);

void BM_SixViewsNight(benchmark::State& state) { SixViews(state, false, true); }
BENCHMARK(BM_SixViewsNight)
    ->Args({1600, 900})
    ->MeasureProcessCPUTime()
    ->Unit(benchmark::kMillisecond);

void BM_SixViewsClearFloor(benchmark::State& state) {
  render::CameraRenderer& renderer = Renderer();
  const std::vector<CameraSpec> rig =
      Rig(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)), false);
  std::vector<CameraImage> images;
  renderer.RenderClearOnly(rig, images);
  for (auto _ : state) {
    renderer.RenderClearOnly(rig, images);
    benchmark::DoNotOptimize(images.data());
  }
}
BENCHMARK(BM_SixViewsClearFloor)
    ->Args({1600, 900})
    ->Args({800, 450})
    ->MeasureProcessCPUTime()
    ->Unit(benchmark::kMillisecond);

// The bound of one shaded layer on its own: clear, one flat quad per viewport, read-back.
void BM_SixViewsFlatLayer(benchmark::State& state) {
  render::CameraRenderer& renderer = Renderer();
  const std::vector<CameraSpec> rig =
      Rig(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)), false);
  std::vector<CameraImage> images;
  renderer.RenderFlatLayer(rig, images);
  for (auto _ : state) {
    renderer.RenderFlatLayer(rig, images);
    benchmark::DoNotOptimize(images.data());
  }
}
BENCHMARK(BM_SixViewsFlatLayer)
    ->Args({1600, 900})
    ->Args({800, 450})
    ->MeasureProcessCPUTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace loopbench
