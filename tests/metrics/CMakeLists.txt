loopbench_add_test(metrics_test
  SOURCES
    route_completion_test.cc
    collision_test.cc
    red_light_test.cc
    termination_test.cc
    summary_test.cc
    results_io_test.cc
    lane_criteria_test.cc
    scenario_criteria_test.cc
    comfort_test.cc
    abilities_test.cc
    trace_io_test.cc
    tables_test.cc
  DEPS loopbench::metrics
  LABEL unit)
