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
