# The example C plugin, built by the tree: libloopbench_example_plugin.so.
add_library(loopbench_example_plugin MODULE example_plugin.c)
target_include_directories(loopbench_example_plugin PRIVATE ${CMAKE_SOURCE_DIR}/agents/include)
target_compile_options(loopbench_example_plugin PRIVATE -Wall -Wextra -Wconversion -Wshadow)
if(LOOPBENCH_WERROR)
  target_compile_options(loopbench_example_plugin PRIVATE -Werror)
endif()
target_link_libraries(loopbench_example_plugin PRIVATE m)
set_target_properties(loopbench_example_plugin PROPERTIES
  PREFIX "lib" C_VISIBILITY_PRESET hidden
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/examples/plugin_example)
