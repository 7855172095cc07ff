# Fixture nets, built from the plain-XML sources in data/ by netconvert at build time.
set(SIM_TEST_NET_DIR ${CMAKE_CURRENT_BINARY_DIR}/nets)
set(SIM_TEST_NETS)
function(sim_test_net name)
  cmake_parse_arguments(ARG "" "NODES;EDGES" "OPTIONS" ${ARGN})
  set(output ${SIM_TEST_NET_DIR}/${name}.net.xml)
  set(nodes ${CMAKE_CURRENT_SOURCE_DIR}/data/${ARG_NODES}.nod.xml)
  set(edges ${CMAKE_CURRENT_SOURCE_DIR}/data/${ARG_EDGES}.edg.xml)
  add_custom_command(
    OUTPUT ${output}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${SIM_TEST_NET_DIR}
    COMMAND ${CMAKE_COMMAND} -E env SUMO_HOME=${LOOPBENCH_SUMO_HOME} ${NETCONVERT_EXECUTABLE}
            --node-files=${nodes} --edge-files=${edges} --no-turnarounds true
            --offset.disable-normalization true ${ARG_OPTIONS} --output-file=${output}
            --no-warnings true --log ${SIM_TEST_NET_DIR}/${name}.log
    DEPENDS ${nodes} ${edges}
    COMMENT "netconvert ${name}.net.xml"
    VERBATIM)
  set(SIM_TEST_NETS ${SIM_TEST_NETS} ${output} PARENT_SCOPE)
endfunction()

sim_test_net(straight NODES straight EDGES straight)
sim_test_net(single_lane NODES straight EDGES single_lane)
sim_test_net(junction NODES junction EDGES junction)
sim_test_net(tls NODES junction EDGES junction OPTIONS --tls.set centre)
sim_test_net(sidewalks NODES junction EDGES junction_sidewalks OPTIONS --crossings.guess true)
add_custom_target(sim_test_nets DEPENDS ${SIM_TEST_NETS})

# Unit tests: ego model and Box2D contacts (no SUMO).
loopbench_add_test(sim_test
  SOURCES ego_model_test.cc contact_detector_test.cc
  DEPS loopbench::sim box2d::box2d
  LABEL unit)
target_include_directories(sim_test PRIVATE ${CMAKE_SOURCE_DIR}/sim/src)

# Integration tests: the World with real libsumo on the fixture nets.
loopbench_add_test(sim_world_test
  SOURCES world_test.cc actors_test.cc background_test.cc
  DEPS loopbench::sim
  LABEL integration)
target_compile_definitions(sim_world_test PRIVATE SIM_TEST_NET_DIR="${SIM_TEST_NET_DIR}")
add_dependencies(sim_world_test sim_test_nets)

# BackgroundActivity that does not jam the ego's way (junction entries, actors off the road).
loopbench_add_test(sim_background_jam_test
  SOURCES background_jam_test.cc
  DEPS loopbench::sim
  LABEL integration)
target_compile_definitions(sim_background_jam_test PRIVATE SIM_TEST_NET_DIR="${SIM_TEST_NET_DIR}")
add_dependencies(sim_background_jam_test sim_test_nets)
# `--target sim_test` builds every sim test.
add_dependencies(sim_test sim_world_test)
