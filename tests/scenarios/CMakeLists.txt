loopbench_add_test(scenarios_test SOURCES suite_test.cc DEPS loopbench::scenarios LABEL unit)
# The language, validation and the engine on the built-in towns (reads the nets netconvert builds).
loopbench_add_test(scenario_language_test SOURCES scenario_test.cc
  DEPS loopbench::scenarios loopbench::routes LABEL unit)
add_dependencies(scenario_language_test loopbench_towns)
