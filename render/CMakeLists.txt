# render: bird's-eye-view images of the road network, the ego, actors, signals and the route.
loopbench_add_module(render
  SOURCES src/bev.cc
  PUBLIC_DEPS loopbench::common loopbench::routes
  PRIVATE_DEPS ${OpenCV_LIBS})
target_include_directories(loopbench_render PRIVATE ${OpenCV_INCLUDE_DIRS})
