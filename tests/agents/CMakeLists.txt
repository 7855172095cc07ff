# Test plugins: one per way a plugin can be right or wrong.
add_library(loopbench_test_plugin MODULE test_plugin.c)
add_library(loopbench_test_plugin_old MODULE test_plugin.c)
target_compile_definitions(loopbench_test_plugin_old PRIVATE TEST_PLUGIN_OLD_HEADER)
add_library(loopbench_test_plugin_noentry MODULE test_plugin.c)
target_compile_definitions(loopbench_test_plugin_noentry PRIVATE TEST_PLUGIN_NO_ENTRY)
foreach(plugin loopbench_test_plugin loopbench_test_plugin_old loopbench_test_plugin_noentry)
  target_include_directories(${plugin} PRIVATE ${CMAKE_SOURCE_DIR}/agents/include
                                               ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${plugin} PRIVATE m)
  set_target_properties(${plugin} PROPERTIES C_VISIBILITY_PRESET hidden)
endforeach()

# The Python planners need Debian's python3 with python3-numpy (not some other python3 first
# on PATH).
if(EXISTS /usr/bin/python3)
  set(LOOPBENCH_TEST_PYTHON /usr/bin/python3)
else()
  set(LOOPBENCH_TEST_PYTHON python3)
endif()
set(LOOPBENCH_AGENT_TEST_DEFINITIONS
  TEST_PYTHON="${LOOPBENCH_TEST_PYTHON}"
  TEST_PLUGIN="$<TARGET_FILE:loopbench_test_plugin>"
  TEST_PLUGIN_OLD="$<TARGET_FILE:loopbench_test_plugin_old>"
  TEST_PLUGIN_NOENTRY="$<TARGET_FILE:loopbench_test_plugin_noentry>"
  EXAMPLE_PLUGIN="$<TARGET_FILE:loopbench_example_plugin>"
  TEMPLATE_PLUGIN="$<TARGET_FILE:my_planner>")

loopbench_add_test(agents_test SOURCES route_navigator_test.cc expert_planner_test.cc
  pid_controller_test.cc sensors_test.cc plugin_test.cc process_planner_test.cc
  camera_planner_test.cc
  DEPS loopbench::agents LABEL unit)
target_include_directories(agents_test PRIVATE ${CMAKE_SOURCE_DIR}/agents/src)
target_compile_definitions(agents_test PRIVATE ${LOOPBENCH_AGENT_TEST_DEFINITIONS})
add_dependencies(agents_test loopbench_test_plugin loopbench_test_plugin_old
  loopbench_test_plugin_noentry loopbench_example_plugin my_planner)

# The expert's gap acceptance against synthetic flows, in closed loop.
loopbench_add_test(agents_expert_junction_test SOURCES expert_junction_test.cc
  DEPS loopbench::agents LABEL unit)
target_include_directories(agents_expert_junction_test PRIVATE ${CMAKE_SOURCE_DIR}/agents/src)

loopbench_add_test(agents_expert_bypass_test SOURCES expert_bypass_test.cc
  DEPS loopbench::agents LABEL unit)
target_include_directories(agents_expert_bypass_test PRIVATE ${CMAKE_SOURCE_DIR}/agents/src)

# The expert's merging (on-ramp into a flow, a car cutting in) in closed loop.
loopbench_add_test(agents_expert_merge_test SOURCES expert_merge_test.cc
  DEPS loopbench::agents LABEL unit)
target_include_directories(agents_expert_merge_test PRIVATE ${CMAKE_SOURCE_DIR}/agents/src)

loopbench_add_test(agents_integration_test SOURCES ways_in_integration_test.cc
  DEPS loopbench::runner loopbench::agents loopbench::scenarios loopbench::metrics
  LABEL integration)
target_compile_definitions(agents_integration_test PRIVATE ${LOOPBENCH_AGENT_TEST_DEFINITIONS})
add_dependencies(agents_integration_test loopbench_test_plugin loopbench_example_plugin)

# Camera images to a process planner with no copy (the renderer writes into its shared memory).
loopbench_add_test(agents_process_images_test SOURCES process_images_test.cc
  DEPS loopbench::agents loopbench::render loopbench::routes LABEL unit)
target_compile_definitions(agents_process_images_test PRIVATE ${LOOPBENCH_AGENT_TEST_DEFINITIONS})
loopbench_add_test(agents_process_camera_loop_test SOURCES process_camera_loop_test.cc
  DEPS loopbench::runner loopbench::agents loopbench::scenarios LABEL integration)
target_compile_definitions(agents_process_camera_loop_test PRIVATE
  ${LOOPBENCH_AGENT_TEST_DEFINITIONS})

# The expert at a light that turns red with its front already over the stop line.
loopbench_add_test(agents_expert_lights_test SOURCES expert_lights_test.cc
  DEPS loopbench::agents LABEL unit)
target_include_directories(agents_expert_lights_test PRIVATE ${CMAKE_SOURCE_DIR}/agents/src)
