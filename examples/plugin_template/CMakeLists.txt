# A planner plugin for loopbench: copy this folder out of the tree and build it with
#   cmake -S . -B build -DLOOPBENCH_INCLUDE_DIR=/path/to/loopbench/agents/include
#   cmake --build build
# then run  loopbench run --agent build/libmy_planner.so
# The plugin needs only the one C header loopbench/agents/plugin_abi.h: no loopbench library
# is linked, so it may use any compiler, standard library or dependency of its own.
cmake_minimum_required(VERSION 3.16)
project(my_planner LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

# Where plugin_abi.h lives; the default finds it when this folder sits in the loopbench tree.
set(LOOPBENCH_INCLUDE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../../agents/include"
    CACHE PATH "loopbench's agents/include folder (holds loopbench/agents/plugin_abi.h)")
if(NOT EXISTS "${LOOPBENCH_INCLUDE_DIR}/loopbench/agents/plugin_abi.h")
  message(FATAL_ERROR "plugin_abi.h not found under LOOPBENCH_INCLUDE_DIR=${LOOPBENCH_INCLUDE_DIR}; "
                      "pass -DLOOPBENCH_INCLUDE_DIR=/path/to/loopbench/agents/include")
endif()

add_library(my_planner MODULE my_planner.cc)
target_include_directories(my_planner PRIVATE "${LOOPBENCH_INCLUDE_DIR}")
# Export only the entry point; keep everything else (and any static dependency) private.
set_target_properties(my_planner PROPERTIES PREFIX "lib" CXX_VISIBILITY_PRESET hidden
                                            VISIBILITY_INLINES_HIDDEN ON)
target_compile_options(my_planner PRIVATE -Wall -Wextra)
