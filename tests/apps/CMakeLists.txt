loopbench_add_test(cli_test SOURCES cli_test.cc DEPS loopbench::common LABEL integration)
add_dependencies(cli_test loopbench)
