# metrics: Bench2Drive criteria, route records, aggregates, results files and tables.
loopbench_add_module(metrics
  SOURCES
    src/py_format.cc
    src/route_completion.cc
    src/blocked_criterion.cc
    src/collision_criterion.cc
    src/red_light_criterion.cc
    src/min_speed_criterion.cc
    src/route_evaluator.cc
    src/route_record.cc
    src/results_io.cc
    src/tables.cc
    src/lane_criteria.cc
    src/scenario_criteria.cc
    src/comfort.cc
    src/abilities.cc
    src/trace_io.cc
    src/run_results.cc
  PUBLIC_DEPS loopbench::common
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
