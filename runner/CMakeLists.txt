# runner: the episode loop, suite runs in worker processes, and the results folder.
loopbench_add_module(runner
  SOURCES src/closed_loop.cc src/episode.cc src/scripted_actor.cc src/suite_runner.cc
          src/worker_pool.cc src/run_files.cc src/merge.cc src/visibility_log.cc
  PUBLIC_DEPS loopbench::common loopbench::agents loopbench::metrics loopbench::routes
              loopbench::scenarios
  PRIVATE_DEPS loopbench::sim loopbench::render)
target_compile_definitions(loopbench_runner PRIVATE LOOPBENCH_VERSION="${PROJECT_VERSION}")

# The commit the manifest records, read when CMake configures (reconfigure to refresh it);
# "unknown" outside a git checkout.
execute_process(COMMAND git rev-parse HEAD
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
  OUTPUT_VARIABLE LOOPBENCH_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE
  RESULT_VARIABLE LOOPBENCH_GIT_RESULT ERROR_QUIET)
if(NOT LOOPBENCH_GIT_RESULT EQUAL 0 OR NOT LOOPBENCH_GIT_COMMIT)
  set(LOOPBENCH_GIT_COMMIT unknown)
endif()
set_property(SOURCE src/run_files.cc APPEND PROPERTY
  COMPILE_DEFINITIONS LOOPBENCH_GIT_COMMIT="${LOOPBENCH_GIT_COMMIT}")
