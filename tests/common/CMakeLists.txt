loopbench_add_test(common_test SOURCES geometry_test.cc random_test.cc DEPS loopbench::common)
