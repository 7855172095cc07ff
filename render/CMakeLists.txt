# render: bird's-eye-view images (OpenCV) and the OSMesa cameras.
loopbench_add_module(render
  SOURCES src/bev.cc src/camera_renderer.cc src/camera_setup.cc src/camera_view.cc src/gl_program.cc src/scene_geometry.cc
    src/video.cc src/visibility.cc
  PUBLIC_DEPS loopbench::common loopbench::routes
  PRIVATE_DEPS ${OpenCV_LIBS} PkgConfig::OSMESA)
target_include_directories(loopbench_render PRIVATE ${OpenCV_INCLUDE_DIRS})
