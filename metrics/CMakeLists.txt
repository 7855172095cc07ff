# metrics: Bench2Drive criteria, route records, aggregates, results files and tables.
loopbench_add_module(metrics
  SOURCES src/route_evaluator.cc src/route_record.cc src/results_io.cc src/tables.cc
  PUBLIC_DEPS loopbench::common
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
