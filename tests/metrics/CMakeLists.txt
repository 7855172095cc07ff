loopbench_add_test(metrics_test
  SOURCES
    route_completion_test.cc
    collision_test.cc
    red_light_test.cc
    termination_test.cc
    summary_test.cc
    results_io_test.cc
  DEPS loopbench::metrics
  LABEL unit)
