di_add_test(tasks_test
  SOURCES tasks_test.cpp
  LIBS di_tasks)
