# bench: Google Benchmark programs. Speed is measured here, never in timed tests.
find_package(benchmark REQUIRED)

add_executable(loopbench_bench nearest_lane_bench.cc closed_loop_bench.cc)
target_link_libraries(loopbench_bench PRIVATE
  loopbench::common loopbench::routes loopbench::sim loopbench::agents loopbench::metrics
  loopbench::runner loopbench::scenarios
  loopbench::options benchmark::benchmark_main)
# The CARLA nets live next to the clone; BM_NearestLane skips with an error when they are absent.
target_compile_definitions(loopbench_bench PRIVATE
  LOOPBENCH_SHARED_DATA="${CMAKE_SOURCE_DIR}/../shared/data")
