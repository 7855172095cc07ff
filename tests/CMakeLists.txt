# Tests mirror the modules. Labels: unit (fast), integration (real SUMO), data (needs ../shared/data),
# long (whole suites; not in the default run).
find_package(GTest REQUIRED)
include(GoogleTest)

# Where the real third-party inputs live; tests that need them skip when absent.
set(LOOPBENCH_SHARED_DATA "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH "Folder of third-party test data")

function(loopbench_add_test name)
  cmake_parse_arguments(ARG "" "LABEL" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} loopbench::options GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    LOOPBENCH_SHARED_DATA="${LOOPBENCH_SHARED_DATA}"
    LOOPBENCH_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    LOOPBENCH_BINARY_DIR="${CMAKE_BINARY_DIR}")
  if(NOT ARG_LABEL)
    set(ARG_LABEL unit)
  endif()
  gtest_discover_tests(${name} TEST_PREFIX "${name}." PROPERTIES LABELS ${ARG_LABEL} DISCOVERY_TIMEOUT 60)
endfunction()

foreach(module common routes sim metrics agents scenarios render runner apps)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
