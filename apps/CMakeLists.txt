# Thin main programs.
add_executable(loopbench loopbench_main.cc)
target_link_libraries(loopbench PRIVATE loopbench::runner loopbench::options)
set_target_properties(loopbench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
