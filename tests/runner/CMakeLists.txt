loopbench_add_test(runner_integration_test SOURCES episode_test.cc suite_runner_test.cc
  DEPS loopbench::runner loopbench::scenarios loopbench::metrics LABEL integration)
loopbench_add_test(runner_parallel_test SOURCES parallel_runner_test.cc
  DEPS loopbench::runner loopbench::metrics LABEL integration)
loopbench_add_test(runner_scenario_test SOURCES scenario_loop_test.cc
  DEPS loopbench::runner loopbench::scenarios LABEL integration)
loopbench_add_test(runner_camera_test SOURCES camera_loop_test.cc
  DEPS loopbench::runner loopbench::scenarios loopbench::agents LABEL integration)

# A plugin that segfaults, aborts or hangs in its step, and the runner test that uses it.
add_library(loopbench_crash_plugin MODULE crash_plugin.c)
target_include_directories(loopbench_crash_plugin PRIVATE ${CMAKE_SOURCE_DIR}/agents/include)
set_target_properties(loopbench_crash_plugin PROPERTIES C_VISIBILITY_PRESET hidden)
loopbench_add_test(runner_agent_crash_test SOURCES agent_crash_test.cc
  DEPS loopbench::runner LABEL integration)
target_compile_definitions(runner_agent_crash_test PRIVATE
  CRASH_PLUGIN="$<TARGET_FILE:loopbench_crash_plugin>")
add_dependencies(runner_agent_crash_test loopbench_crash_plugin)
