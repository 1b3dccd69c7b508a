di_add_test(demo_test
  SOURCES demonstration_test.cpp
  LIBS di_demo di_tasks)
di_add_test(track_test
  SOURCES track_test.cpp
  LIBS di_demo di_tasks)
# Perceived demonstrations and problems: tracks without a gripper log, tracks that end right
# after a release, import-problem.
di_add_test(perceived_test
  SOURCES perceived_test.cpp
  LIBS di_demo di_tasks)
