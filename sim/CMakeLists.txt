# sim: the World (ego model, Box2D contacts, SUMO background traffic through libsumo).
loopbench_add_module(sim
  SOURCES src/actors.cc src/controllers.cc src/ego_model.cc src/world.cc src/contact_detector.cc src/sumo_traffic.cc src/background_activity.cc
    src/line_of_sight.cc
  PUBLIC_DEPS loopbench::common
  PRIVATE_DEPS box2d::box2d libsumo::libsumo)
