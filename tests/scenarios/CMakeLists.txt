loopbench_add_test(scenarios_test SOURCES suite_test.cc DEPS loopbench::scenarios LABEL unit)
