# scenarios: the scenario language (YAML), its engine, the Bench2Drive types and the suites.
loopbench_add_module(scenarios
  SOURCES src/suite_loader.cc src/value.cc src/scenario_schema.cc src/scenario_parser.cc
          src/geometry.cc src/scenario_episode.cc src/scenario_validate.cc src/weather.cc src/sim_world.cc
          src/bench2drive_import.cc src/dos_import.cc
  PUBLIC_DEPS loopbench::common loopbench::routes
  PRIVATE_DEPS loopbench::sim yaml-cpp)
target_compile_definitions(loopbench_scenarios PRIVATE
  LOOPBENCH_SUITES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/suites"
  LOOPBENCH_SCENARIO_TYPES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/types")
