# Third-party packages, all from Debian 12's archive (scripts/setup.sh installs them).
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(pugixml REQUIRED)
find_package(box2d 2.4 REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)

# libsumo (C++): Debian's sumo package ships headers in /usr/include/libsumo and libsumocpp.so.
find_path(LIBSUMO_INCLUDE_DIR libsumo/libsumo.h REQUIRED)
find_library(LIBSUMO_LIBRARY sumocpp REQUIRED)
add_library(libsumo::libsumo UNKNOWN IMPORTED)
set_target_properties(libsumo::libsumo PROPERTIES
  IMPORTED_LOCATION ${LIBSUMO_LIBRARY}
  INTERFACE_INCLUDE_DIRECTORIES ${LIBSUMO_INCLUDE_DIR})

find_program(NETCONVERT_EXECUTABLE netconvert REQUIRED)
# SUMO's data (schemas, typemaps) comes with sumo-tools; netconvert needs SUMO_HOME to find it.
if(DEFINED ENV{SUMO_HOME})
  set(LOOPBENCH_SUMO_HOME $ENV{SUMO_HOME})
else()
  set(LOOPBENCH_SUMO_HOME /usr/share/sumo)
endif()
