di_add_test(physics_test
  SOURCES timing_test.cpp world_test.cpp geometry_test.cpp
  LIBS di_physics di_motion di_world)
