loopbench_add_test(runner_integration_test SOURCES episode_test.cc suite_runner_test.cc
  DEPS loopbench::runner loopbench::scenarios loopbench::metrics LABEL integration)
loopbench_add_test(runner_parallel_test SOURCES parallel_runner_test.cc
  DEPS loopbench::runner loopbench::metrics LABEL integration)
loopbench_add_test(runner_scenario_test SOURCES scenario_loop_test.cc
  DEPS loopbench::runner loopbench::scenarios LABEL integration)
loopbench_add_test(runner_camera_test SOURCES camera_loop_test.cc
  DEPS loopbench::runner loopbench::scenarios loopbench::agents LABEL integration)
