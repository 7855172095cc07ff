loopbench_add_test(routes_test
  SOURCES road_network_test.cc route_file_test.cc route_planner_test.cc towns_test.cc
          built_in_towns_test.cc
  DEPS loopbench::routes
  LABEL unit)
# The town tests read the net netconvert builds.
add_dependencies(routes_test loopbench_towns)
