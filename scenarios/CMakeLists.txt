# scenarios: suite files (and, later, the scenario language and the Bench2Drive/DOS types).
loopbench_add_module(scenarios
  SOURCES src/suite_loader.cc
  PUBLIC_DEPS loopbench::common
  PRIVATE_DEPS loopbench::routes yaml-cpp)
target_compile_definitions(loopbench_scenarios PRIVATE
  LOOPBENCH_SUITES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/suites")
