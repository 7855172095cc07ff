loopbench_add_test(routes_test
  SOURCES road_network_test.cc route_file_test.cc route_planner_test.cc towns_test.cc
          built_in_towns_test.cc
  DEPS loopbench::routes
  LABEL unit)
# The town tests read the net netconvert builds.
add_dependencies(routes_test loopbench_towns)
# import-town on CARLA's Town01 (about a second: one netconvert run).
loopbench_add_test(routes_import_test
  SOURCES import_town_test.cc
  DEPS loopbench::routes
  LABEL integration)
# Every Bench2Drive/DOS route on every CARLA town of the shared data (imports eight maps).
loopbench_add_test(routes_real_towns_report
  SOURCES real_towns_report_test.cc
  DEPS loopbench::routes
  LABEL long)
# The <scenario> elements of route files (a written file and ../shared/data's bench2drive220.xml).
loopbench_add_test(routes_scenarios_real_test
  SOURCES route_scenarios_real_test.cc
  DEPS loopbench::routes
  LABEL unit)
