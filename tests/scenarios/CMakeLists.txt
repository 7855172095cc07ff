loopbench_add_test(scenarios_test SOURCES suite_test.cc DEPS loopbench::scenarios LABEL unit)
# The language, validation and the engine on the built-in towns (reads the nets netconvert builds).
loopbench_add_test(scenario_language_test SOURCES scenario_test.cc
  DEPS loopbench::scenarios loopbench::routes LABEL unit)
add_dependencies(scenario_language_test loopbench_towns)
# The engine over the real World (SUMO in process).
loopbench_add_test(scenario_sim_world_test SOURCES sim_world_test.cc
  DEPS loopbench::scenarios loopbench::sim loopbench::routes LABEL integration)
add_dependencies(scenario_sim_world_test loopbench_towns)
# DOS: the four types, the dos100 cases on their towns and the walkers' trigger formulas.
loopbench_add_test(scenario_dos_test SOURCES dos_test.cc
  DEPS loopbench::scenarios loopbench::routes LABEL unit)
add_dependencies(scenario_dos_test loopbench_towns)
# DOS occlusion: the 2D line of sight over every dos100 case (the hidden actor really hidden).
loopbench_add_test(scenario_dos_occlusion_test SOURCES dos_occlusion_test.cc
  DEPS loopbench::scenarios loopbench::routes loopbench::sim LABEL unit)
add_dependencies(scenario_dos_occlusion_test loopbench_towns)
# The real route files of ../shared/data (Bench2Drive-220, DOS's 100 cases) on the CARLA towns
# imported once into <build>/carla_towns; the whole sets start in the long test.
loopbench_add_test(scenario_route_import_test SOURCES route_import_test.cc
  DEPS loopbench::scenarios loopbench::runner loopbench::agents loopbench::routes LABEL integration)
loopbench_add_test(scenario_route_import_long_test SOURCES route_import_long_test.cc
  DEPS loopbench::scenarios loopbench::runner loopbench::agents loopbench::routes LABEL long)
# Long: all 220 bench2drive220 routes with the expert and with lane-follow, then the outcome
# table's invariants (scripts/outcome_table.py --check); the table lands in the build folder.
find_program(LOOPBENCH_OUTCOMES_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
add_test(NAME scenario_bench2drive220_outcomes
  COMMAND ${LOOPBENCH_OUTCOMES_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/bench2drive220_outcomes_test.py
          $<TARGET_FILE:loopbench> ${CMAKE_BINARY_DIR}/bench2drive220_outcomes)
set_tests_properties(scenario_bench2drive220_outcomes PROPERTIES LABELS long TIMEOUT 3600)
# Long: dos100 with lane-follow and the expert: the blind baseline hits the hidden actors.
loopbench_add_test(scenario_dos100_outcomes_test SOURCES dos_outcomes_test.cc
  DEPS loopbench::runner loopbench::metrics LABEL long)
add_dependencies(scenario_dos100_outcomes_test loopbench_towns)
# Two dos100 cases with the expert: background cars do not run into it inside a junction.
loopbench_add_test(scenario_dos_rear_end_test SOURCES dos_rear_end_test.cc
  DEPS loopbench::runner loopbench::metrics LABEL integration)
add_dependencies(scenario_dos_rear_end_test loopbench_towns)
