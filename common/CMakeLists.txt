loopbench_add_module(common
  SOURCES src/geometry.cc src/names.cc src/error.cc src/random.cc src/camera.cc)
