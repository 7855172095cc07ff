// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// What the external-process path adds per step over the in-process path with Bench2Drive's six
// 1600x900 BGRA cameras, the image hand-off included on both sides. Each iteration stands in
// for one tick: the renderer's readback (a memcpy of six pre-rendered frames, as glReadPixels
// writes them) to where the planner gets them, then the planner's Step, which reads pixel (0,
// 0) of every camera.
//   InProcess      readback into CameraImage::bgra; a C++ planner reads them in place.
//   Process        readback into the planner's shared memory (Planner::ImageBuffers, what
//                  runner::ClosedLoop does through CameraRenderer::RenderInto); the Python
//                  planner maps them: no copy.
//   ProcessCopy    readback into CameraImage::bgra, then copied into the shared memory (what
//                  a harness that does not lend the buffers gets; the path before RenderInto).
//   StepOnly_*     the Step alone (pixels already in place), in-process and process.
//   Readback_*     the readback alone, to either destination.
// Per-step overhead of the process path = Process - InProcess, or, with less noise on a loaded
// machine, (StepOnly_Process - StepOnly_InProcess) + (Readback_SharedMemory - Readback_Vectors).
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "loopbench/agents/planner.h"
#include "loopbench/agents/process_planner.h"

namespace loopbench {
namespace {

class PixelReader final : public agents::Planner {
 public:
  void Reset(std::uint64_t /*seed*/) override {}
  VehicleControl Step(const agents::Observation& observation) override {
    int touched = 0;
    for (const CameraImage* image : observation.cameras) touched += image->bgra[0];
    VehicleControl control;
    control.throttle = touched > 0 ? 0.5 : 0.4;
    return control;
  }
  bool privileged() const override { return false; }
  SensorRequest sensors() const override { return {Bench2DriveCameraRig()}; }
};

/// Six frames with varied bytes, made once: what the renderer would have drawn.
const std::vector<std::vector<std::uint8_t>>& Frames() {
  static const std::vector<std::vector<std::uint8_t>> frames = [] {
    std::vector<std::vector<std::uint8_t>> out;
    std::uint32_t x = 12345;
    for (const CameraSpec& spec : Bench2DriveCameraRig()) {
      std::vector<std::uint8_t> frame(static_cast<std::size_t>(spec.width) * spec.height * 4);
      for (std::uint8_t& b : frame) {
        x = x * 1664525u + 1013904223u;
        b = static_cast<std::uint8_t>(x >> 24);
      }
      out.push_back(std::move(frame));
    }
    return out;
  }();
  return frames;
}

struct StepInputs {
  std::vector<RoutePoint> plan;
  std::vector<CameraImage> images;
  agents::Observation observation;
};

/// The observation of every iteration; images sized and named as the rig says.
void Prepare(StepInputs& tick, bool with_pixels) {
  for (int i = 0; i <= 10; ++i) {
    RoutePoint p;
    p.pose = {{50.0 * i, 0.0}, 0.0};
    tick.plan.push_back(p);
  }
  for (const CameraSpec& spec : Bench2DriveCameraRig()) {
    CameraImage image;
    image.id = spec.id;
    image.width = spec.width;
    image.height = spec.height;
    if (with_pixels) image.bgra.resize(static_cast<std::size_t>(spec.width) * spec.height * 4);
    tick.images.push_back(std::move(image));
  }
  tick.observation.global_plan = &tick.plan;
  tick.observation.target_point = {50.0, 0.0};
  tick.observation.ego.pose = {{10.0, 0.0}, 0.0};
  agents::FillEgoSensors(tick.observation);
  for (const CameraImage& image : tick.images) tick.observation.cameras.push_back(&image);
}

/// One tick: the readback of every camera to where the planner gets its pixels (when
/// `readback`), then the planner's Step (when `step`).
void Run(benchmark::State& state, agents::Planner& planner, bool lend, bool readback = true,
         bool step = true) {
  const auto& frames = Frames();
  StepInputs tick;
  Prepare(tick, !lend);
  planner.Reset(0);
  std::vector<std::span<std::byte>> buffers;
  if (lend) buffers = planner.ImageBuffers();
  if (lend && buffers.size() != frames.size()) {
    state.SkipWithError("the planner lends no image buffers");
    return;
  }
  Tick count = 0;
  for (auto _ : state) {
    tick.observation.tick = ++count;
    for (std::size_t c = 0; readback && c < frames.size(); ++c) {
      void* to = lend ? static_cast<void*>(buffers[c].data())
                      : static_cast<void*>(tick.images[c].bgra.data());
      std::memcpy(to, frames[c].data(), frames[c].size());  // the readback
    }
    if (step) benchmark::DoNotOptimize(planner.Step(tick.observation));
    benchmark::ClobberMemory();
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * 6 * 1600 * 900 * 4);
}

std::unique_ptr<agents::Planner> PythonPixelReader() {
  return agents::MakeProcessPlanner("PLANNER_READ=pixel " + std::string(LOOPBENCH_PYTHON) + " " +
                                    LOOPBENCH_SOURCE_DIR +
                                    "/tests/agents/process_image_planner.py");
}

void BM_SixCameraStep_InProcess(benchmark::State& state) {
  PixelReader planner;
  Run(state, planner, false);
}
BENCHMARK(BM_SixCameraStep_InProcess)->Unit(benchmark::kMicrosecond)->UseRealTime();

void BM_SixCameraStep_Process(benchmark::State& state) {
  auto planner = PythonPixelReader();
  Run(state, *planner, true);
}
BENCHMARK(BM_SixCameraStep_Process)->Unit(benchmark::kMicrosecond)->UseRealTime();

void BM_SixCameraStep_ProcessCopy(benchmark::State& state) {
  auto planner = PythonPixelReader();
  Run(state, *planner, false);
}
BENCHMARK(BM_SixCameraStep_ProcessCopy)->Unit(benchmark::kMicrosecond)->UseRealTime();

// The Step alone, the images' pixels already where the planner reads them: what the process
// path adds, free of the readback's memory traffic (and of its noise on a loaded machine).
void BM_SixCameraStepOnly_InProcess(benchmark::State& state) {
  PixelReader planner;
  Run(state, planner, false, false, true);
}
BENCHMARK(BM_SixCameraStepOnly_InProcess)->Unit(benchmark::kMicrosecond)->UseRealTime();

void BM_SixCameraStepOnly_Process(benchmark::State& state) {
  auto planner = PythonPixelReader();
  Run(state, *planner, true, false, true);
}
BENCHMARK(BM_SixCameraStepOnly_Process)->Unit(benchmark::kMicrosecond)->UseRealTime();

// The readback alone, into the images' vectors and into the planner's shared memory: whether
// the destination itself costs anything.
void BM_SixCameraReadback_Vectors(benchmark::State& state) {
  auto planner = PythonPixelReader();
  Run(state, *planner, false, true, false);
}
BENCHMARK(BM_SixCameraReadback_Vectors)->Unit(benchmark::kMicrosecond)->UseRealTime();

void BM_SixCameraReadback_SharedMemory(benchmark::State& state) {
  auto planner = PythonPixelReader();
  Run(state, *planner, true, true, false);
}
BENCHMARK(BM_SixCameraReadback_SharedMemory)->Unit(benchmark::kMicrosecond)->UseRealTime();

}  // namespace
}  // namespace loopbench
