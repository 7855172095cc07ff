// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// Whole suite runs as a user starts them (`loopbench run`): the wall time of the default suite
// and of a synthetic 40-route suite on town01_grid, with 1 and 2 worker processes, expert
// planner, no cameras. Each iteration is a fresh run into a fresh folder, start-up included.
#include <filesystem>
#include <fstream>
#include <string>

#include <benchmark/benchmark.h>

#include "loopbench/runner/suite_runner.h"
#include "loopbench/scenarios/suite.h"

namespace loopbench {
namespace {

namespace fs = std::filesystem;

fs::path BenchDir() { return fs::temp_directory_path() / "loopbench_runner_bench"; }

/// 40 routes: the default suite's five routes (both junctions, straight and turning), eight
/// times each under their own ids, so that each has its own seed and traffic.
const fs::path& SyntheticSuite() {
  static const fs::path file = [] {
    fs::create_directories(BenchDir());
    const fs::path path = BenchDir() / "town01_grid_40.yaml";
    std::ofstream out(path);
    out << "name: town01_grid_40\ntown: town01_grid\nseed: 40\nbackground_vehicles: 30\n"
           "routes:\n";
    const char* keypoints[] = {"[[20, 197], [380, 197]]", "[[30, 197], [203, 370]]",
                               "[[203, 30], [370, 197]]", "[[20, -3], [380, -3]]",
                               "[[197, 170], [197, 40], [370, -3]]"};
    for (int copy = 0; copy < 8; ++copy) {
      for (int route = 0; route < 5; ++route) {
        out << "  - id: r" << copy << "_" << route << "\n    keypoints: " << keypoints[route]
            << "\n";
      }
    }
    return path;
  }();
  return file;
}

void RunOnce(benchmark::State& state, const std::string& suite) {
  runner::RunOptions options;
  options.suite = suite;
  options.agent = "expert";
  options.workers = static_cast<int>(state.range(0));
  options.out_dir = BenchDir() / "out";
  options.overwrite = true;
  int routes = 0;
  for (auto _ : state) {
    routes = static_cast<int>(runner::RunSuite(options).records.size());
  }
  state.counters["routes"] = routes;
  state.counters["routes_per_s"] =
      benchmark::Counter(routes, benchmark::Counter::kIsIterationInvariantRate);
}

void BM_RunDefaultSuite(benchmark::State& state) { RunOnce(state, scenarios::kDefaultSuite); }
void BM_RunSynthetic40Suite(benchmark::State& state) { RunOnce(state, SyntheticSuite().string()); }

// Worker processes run in parallel: wall time (UseRealTime), not this process's CPU time.
BENCHMARK(BM_RunDefaultSuite)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_RunSynthetic40Suite)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);

}  // namespace
}  // namespace loopbench
