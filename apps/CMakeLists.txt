# The `loopbench` command. Each subcommand is one *_command.cc file that registers itself.
file(GLOB LOOPBENCH_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_command.cc)
add_executable(loopbench loopbench_main.cc command.cc list_commands.cc ${LOOPBENCH_COMMAND_SOURCES})
target_link_libraries(loopbench PRIVATE loopbench::runner loopbench::options)
set_target_properties(loopbench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
