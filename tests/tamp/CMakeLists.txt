di_add_test(tamp_test
  SOURCES vocabulary_test.cpp solver_test.cpp problem_io_test.cpp skill_memo_test.cpp
  LIBS di_tasks di_tamp)
# Solves executed in the physical world (MuJoCo): a few seconds of simulation each.
di_add_test(tamp_physics_test
  SOURCES physical_execution_test.cpp
  LIBS di_tasks di_tamp)
