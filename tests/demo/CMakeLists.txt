di_add_test(demo_test
  SOURCES demonstration_test.cpp
  LIBS di_demo di_tasks)
