di_add_test(tasks_test
  SOURCES tasks_test.cpp task_file_test.cpp
  LIBS di_tasks)
# The oracle on the problems beyond the paper's sizes, up to each task's limit (about a minute in
# Release; too slow for the sanitizer run, hence "slow").
di_add_test(tasks_scale_test
  SOURCES tasks_scale_test.cpp
  LIBS di_tasks
  LABEL slow)
di_add_test(generation_digest_test
  SOURCES generation_digest_test.cpp
  LIBS di_tasks)
