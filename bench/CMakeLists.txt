# bench: Google Benchmark programs. Speed is measured here, never in timed tests.
find_package(benchmark REQUIRED)

add_executable(loopbench_bench nearest_lane_bench.cc closed_loop_bench.cc sim_bench.cc
  runner_bench.cc render_bench.cc)
# sim_bench.cc times sim's private contact detector on its own.
target_include_directories(loopbench_bench PRIVATE ${CMAKE_SOURCE_DIR}/sim/src)
target_link_libraries(loopbench_bench PRIVATE
  loopbench::common loopbench::routes loopbench::sim loopbench::agents loopbench::metrics
  loopbench::runner loopbench::scenarios loopbench::render
  loopbench::options benchmark::benchmark_main)
# The CARLA nets live next to the clone; BM_NearestLane skips with an error when they are absent.
target_compile_definitions(loopbench_bench PRIVATE
  LOOPBENCH_SHARED_DATA="${CMAKE_SOURCE_DIR}/../shared/data")
# agents_bench.cc: per-step overhead of built-in, plugin and process planners.
target_sources(loopbench_bench PRIVATE agents_bench.cc)
# process_planner_bench.cc: six-camera step, in-process vs process (images with no copy).
target_sources(loopbench_bench PRIVATE process_planner_bench.cc)
if(EXISTS /usr/bin/python3)
  set(LOOPBENCH_BENCH_PYTHON /usr/bin/python3)
else()
  set(LOOPBENCH_BENCH_PYTHON python3)
endif()
target_compile_definitions(loopbench_bench PRIVATE
  LOOPBENCH_EXAMPLE_PLUGIN="$<TARGET_FILE:loopbench_example_plugin>"
  LOOPBENCH_PYTHON="${LOOPBENCH_BENCH_PYTHON}" LOOPBENCH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(loopbench_bench loopbench_example_plugin)
