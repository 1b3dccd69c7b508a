di_add_test(motion_test
  SOURCES planner_test.cpp skills_test.cpp grasp_test.cpp
  LIBS di_motion di_world)
