# agents: the planner interface, built-in planners, navigation helpers, the PID controller,
# and the two ways in from outside: shared-library plugins (plugin_abi.h) and processes.
loopbench_add_module(agents
  SOURCES src/route_navigator.cc src/route_following.cc src/expert_planner.cc
          src/expert_bypass.cc src/expert_junction.cc src/expert_merge.cc
          src/baseline_planners.cc src/camera_planner.cc src/registry.cc src/sensors.cc
          src/trajectory.cc src/abi_convert.cc src/plugin_planner.cc src/process_planner.cc
  PUBLIC_DEPS loopbench::common
  PRIVATE_DEPS nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})
