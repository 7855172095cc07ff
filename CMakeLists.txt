# loopbench: a headless, CPU-only closed-loop driving benchmark.
cmake_minimum_required(VERSION 3.25)
project(loopbench VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(LOOPBENCH_WERROR "Treat warnings as errors (CI)" OFF)
option(LOOPBENCH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(LOOPBENCH_BUILD_TESTS "Build the tests" ON)
option(LOOPBENCH_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(LoopbenchWarnings)
include(LoopbenchDependencies)

# Modules, in dependency order: each is a static library loopbench::<module>.
add_subdirectory(common)
add_subdirectory(routes)
add_subdirectory(sim)
add_subdirectory(scenarios)
add_subdirectory(render)
add_subdirectory(agents)
add_subdirectory(metrics)
add_subdirectory(runner)
add_subdirectory(apps)
add_subdirectory(examples)

if(LOOPBENCH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(LOOPBENCH_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
