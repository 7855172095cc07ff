# Built-in towns: each is a folder of SUMO plain-XML sources that netconvert turns into a
# .net.xml at build time, in ${CMAKE_BINARY_DIR}/towns. The generated nets are never committed.
set(LOOPBENCH_TOWNS_BUILD_DIR ${CMAKE_BINARY_DIR}/towns)
set(LOOPBENCH_TOWN_NETS)

function(loopbench_add_town name)
  set(src ${CMAKE_CURRENT_SOURCE_DIR}/${name})
  set(out ${LOOPBENCH_TOWNS_BUILD_DIR}/${name}.net.xml)
  file(GLOB town_sources CONFIGURE_DEPENDS ${src}/*.xml ${src}/*.netccfg)
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${LOOPBENCH_TOWNS_BUILD_DIR}
    # SUMO_HOME lets netconvert find its schemas; --no-step-log and a fixed config keep it quiet.
    COMMAND ${CMAKE_COMMAND} -E env SUMO_HOME=${LOOPBENCH_SUMO_HOME}
            ${NETCONVERT_EXECUTABLE} -c ${src}/${name}.netccfg --output-file ${out}
            --log ${LOOPBENCH_TOWNS_BUILD_DIR}/${name}.netconvert.log
    DEPENDS ${town_sources}
    WORKING_DIRECTORY ${src}
    COMMENT "netconvert: building town ${name}"
    VERBATIM)
  set(LOOPBENCH_TOWN_NETS ${LOOPBENCH_TOWN_NETS} ${out} PARENT_SCOPE)
endfunction()

loopbench_add_town(town01_grid)
# Written by generate_towns.py (the generated plain XML is committed, the nets are not).
foreach(town town02_stop_signs town03_one_way town04_arterial town05_parking town06_rural
             town07_highway town08_dos_wide)
  loopbench_add_town(${town})
endforeach()

add_custom_target(loopbench_towns ALL DEPENDS ${LOOPBENCH_TOWN_NETS})
add_dependencies(loopbench_routes loopbench_towns)
target_compile_definitions(loopbench_routes PRIVATE
  LOOPBENCH_TOWNS_DIR="${LOOPBENCH_TOWNS_BUILD_DIR}")
