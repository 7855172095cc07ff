# agents: the planner interface, built-in planners and navigation helpers.
loopbench_add_module(agents
  SOURCES src/route_navigator.cc src/route_following.cc src/expert_planner.cc
          src/baseline_planners.cc src/registry.cc
  PUBLIC_DEPS loopbench::common)
