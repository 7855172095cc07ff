loopbench_add_test(render_test SOURCES bev_test.cc DEPS loopbench::render loopbench::routes LABEL unit)
# The test reads PNGs back with OpenCV and loads the built-in town netconvert builds.
target_include_directories(render_test PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(render_test PRIVATE ${OpenCV_LIBS})
add_dependencies(render_test loopbench_towns)
target_include_directories(render_test PRIVATE ${CMAKE_SOURCE_DIR}/render/src)
loopbench_add_test(render_camera_test SOURCES camera_test.cc
  DEPS loopbench::render loopbench::routes LABEL unit)
add_dependencies(render_camera_test loopbench_towns)
# Visibility ground truth: instance renders of actors in view, hidden and half hidden.
loopbench_add_test(render_visibility_test SOURCES visibility_test.cc
  DEPS loopbench::render loopbench::routes LABEL unit)
add_dependencies(render_visibility_test loopbench_towns)
# Visibility ground truth on DOS_01 and DOS_04 cases of dos100 (scenario engine, cameras).
loopbench_add_test(render_visibility_dos_test SOURCES visibility_dos_test.cc
  DEPS loopbench::render loopbench::scenarios loopbench::routes LABEL unit)
target_include_directories(render_visibility_dos_test PRIVATE ${CMAKE_SOURCE_DIR}/tests/scenarios)
add_dependencies(render_visibility_dos_test loopbench_towns)
# loopbench run --visibility end to end (a DOS_04 case in a worker, SUMO in process).
loopbench_add_test(render_visibility_run_test SOURCES visibility_run_test.cc
  DEPS loopbench::runner LABEL integration)
add_dependencies(render_visibility_run_test loopbench_towns)
