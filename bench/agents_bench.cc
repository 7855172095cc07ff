// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// Per-step overhead of each way a planner comes in: a built-in C++ planner, a shared-library
// plugin (C ABI) and an external process (protocol over a socket, images in shared memory),
// each with no cameras and with six synthetic 1600x900 BGRA images. The planners do almost no
// work, so the times are the harness's cost per step.
#include <memory>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "loopbench/agents/planner.h"
#include "loopbench/agents/process_planner.h"

namespace loopbench {
namespace {

/// An in-process planner doing nothing: the reference.
class NullPlanner final : public agents::Planner {
 public:
  void Reset(std::uint64_t /*seed*/) override {}
  VehicleControl Step(const agents::Observation& observation) override {
    VehicleControl control;
    // Touch the first pixel of each image, as the external planner does.
    for (const CameraImage* image : observation.cameras) control.throttle += image->bgra[0];
    control.throttle = control.throttle > 0.0 ? 0.5 : 0.4;
    return control;
  }
  bool privileged() const override { return false; }
};

struct Inputs {
  std::vector<RoutePoint> plan;
  std::vector<CameraImage> images;
  agents::Observation observation;
};

Inputs& MakeInputs(bool cameras) {
  static Inputs with, without;
  Inputs& inputs = cameras ? with : without;
  if (!inputs.plan.empty()) return inputs;
  for (int i = 0; i <= 10; ++i) {
    RoutePoint p;
    p.pose = {{50.0 * i, 0.0}, 0.0};
    inputs.plan.push_back(p);
  }
  if (cameras) {
    for (const CameraSpec& spec : Bench2DriveCameraRig()) {
      CameraImage image;
      image.id = spec.id;
      image.width = spec.width;
      image.height = spec.height;
      image.bgra.assign(static_cast<size_t>(spec.width) * spec.height * 4, 128);
      inputs.images.push_back(std::move(image));
    }
  }
  inputs.observation.global_plan = &inputs.plan;
  inputs.observation.target_point = {50.0, 0.0};
  inputs.observation.ego.pose = {{10.0, 0.0}, 0.0};
  agents::FillEgoSensors(inputs.observation);
  for (const CameraImage& image : inputs.images) inputs.observation.cameras.push_back(&image);
  return inputs;
}

void RunSteps(benchmark::State& state, agents::Planner& planner, bool cameras) {
  Inputs& inputs = MakeInputs(cameras);
  planner.Reset(0);
  Tick tick = 0;
  for (auto _ : state) {
    inputs.observation.tick = ++tick;
    benchmark::DoNotOptimize(planner.Step(inputs.observation));
  }
}

void BM_PlannerStep_InProcess(benchmark::State& state) {
  NullPlanner planner;
  RunSteps(state, planner, state.range(0) != 0);
}
BENCHMARK(BM_PlannerStep_InProcess)
    ->Arg(0)
    ->Arg(1)
    ->ArgName("cameras")
    ->Unit(benchmark::kMicrosecond);

void BM_PlannerStep_Plugin(benchmark::State& state) {
  auto planner = agents::MakePlanner(LOOPBENCH_EXAMPLE_PLUGIN);
  RunSteps(state, *planner, state.range(0) != 0);
}
BENCHMARK(BM_PlannerStep_Plugin)->Arg(0)->Arg(1)->ArgName("cameras")->Unit(benchmark::kMicrosecond);

void BM_PlannerStep_Process(benchmark::State& state) {
  const bool cameras = state.range(0) != 0;
  // tests/agents/echo_planner.py reads pixel (0, 0) of the last image, through numpy.
  auto planner =
      agents::MakeProcessPlanner(std::string(LOOPBENCH_PYTHON) + " " + LOOPBENCH_SOURCE_DIR +
                                 "/tests/agents/echo_planner.py echo");
  RunSteps(state, *planner, cameras);
}
BENCHMARK(BM_PlannerStep_Process)
    ->Arg(0)
    ->Arg(1)
    ->ArgName("cameras")
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace loopbench
