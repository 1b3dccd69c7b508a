di_add_test(world_test
  SOURCES robot_test.cpp scene_test.cpp collision_test.cpp render_test.cpp gripper_test.cpp
  LIBS di_world)
