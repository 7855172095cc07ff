loopbench_add_test(agents_test SOURCES route_navigator_test.cc expert_planner_test.cc
  DEPS loopbench::agents LABEL unit)
target_include_directories(agents_test PRIVATE ${CMAKE_SOURCE_DIR}/agents/src)
