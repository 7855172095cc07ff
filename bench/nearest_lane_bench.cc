// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// NearestLane on the largest CARLA net (Town04): the per-query time a simulator pays.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <vector>

#include <benchmark/benchmark.h>

#include "loopbench/common/random.h"
#include "loopbench/routes/road_network.h"

namespace loopbench::routes {
namespace {

const std::filesystem::path kTown04 =
    std::filesystem::path(LOOPBENCH_SHARED_DATA) / "carla-sumo-nets/Town04.net.xml";

/// The net and a fixed set of queries near lanes, built once: google benchmark calls the
/// benchmark function several times and loading Town04 must not be timed.
struct NearestLaneFixture {
  RoadNetwork network;
  std::vector<Pose2> queries;
};

const NearestLaneFixture& Fixture() {
  static const NearestLaneFixture fixture = [] {
    NearestLaneFixture built{RoadNetwork::Load(kTown04), {}};
    // Lane shape points plus up to 4 m of offset: where a simulated car actually is.
    RandomStream random(MixSeed(2026, "bench.nearest_lane"));
    const auto& lanes = built.network.lanes();
    const auto lane_count = static_cast<std::int64_t>(lanes.size());
    built.queries.reserve(4096);
    for (int i = 0; i < 4096; ++i) {
      const Lane& lane = lanes[static_cast<size_t>(random.UniformInt(0, lane_count - 1))];
      const auto point_count = static_cast<std::int64_t>(lane.shape.size());
      const Vec2 point = lane.shape[static_cast<size_t>(random.UniformInt(0, point_count - 1))];
      const Vec2 offset{random.Uniform(-4.0, 4.0), random.Uniform(-4.0, 4.0)};
      built.queries.push_back({point + offset, random.Uniform(-3.14159, 3.14159)});
    }
    return built;
  }();
  return fixture;
}

void BM_NearestLane(benchmark::State& state) {
  if (!std::filesystem::is_regular_file(kTown04)) {
    state.SkipWithError(("Town04 net absent: " + kTown04.string()).c_str());
    return;
  }
  const NearestLaneFixture& fixture = Fixture();
  size_t next = 0;
  for (auto _ : state) {
    std::optional<LanePosition> nearest = fixture.network.NearestLane(fixture.queries[next]);
    benchmark::DoNotOptimize(nearest);
    next = (next + 1) % fixture.queries.size();
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["lanes"] = static_cast<double>(fixture.network.lanes().size());
}
BENCHMARK(BM_NearestLane)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace loopbench::routes
