# routes: road networks (SUMO .net.xml), spatial queries, route files, route planning, towns.
loopbench_add_module(routes
  SOURCES src/road_network.cc src/route_file.cc src/route_planner.cc src/route_stop_lines.cc src/towns.cc src/xml_input.cc
    src/import_town.cc src/route_scenarios.cc
  PUBLIC_DEPS loopbench::common
  PRIVATE_DEPS pugixml::pugixml)
add_subdirectory(towns)
target_compile_definitions(loopbench_routes PRIVATE
  LOOPBENCH_NETCONVERT="${NETCONVERT_EXECUTABLE}"
  LOOPBENCH_SUMO_HOME="${LOOPBENCH_SUMO_HOME}"
  LOOPBENCH_ROUTES_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
