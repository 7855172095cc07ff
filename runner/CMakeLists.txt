# runner: the episode loop, suite runs and the results folder.
loopbench_add_module(runner
  SOURCES src/closed_loop.cc src/episode.cc src/scripted_actor.cc src/suite_runner.cc
  PUBLIC_DEPS loopbench::common loopbench::agents loopbench::metrics loopbench::routes
              loopbench::scenarios
  PRIVATE_DEPS loopbench::sim loopbench::render)
target_compile_definitions(loopbench_runner PRIVATE LOOPBENCH_VERSION="${PROJECT_VERSION}")
