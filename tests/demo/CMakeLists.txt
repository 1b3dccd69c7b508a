di_add_test(demo_test
  SOURCES demonstration_test.cpp
  LIBS di_demo di_tasks)
di_add_test(track_test
  SOURCES track_test.cpp
  LIBS di_demo di_tasks)
