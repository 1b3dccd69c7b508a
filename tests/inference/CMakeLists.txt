di_add_test(inference_test SOURCES domain_set_test.cpp domain_builder_test.cpp scores_test.cpp
            symbolic_tester_test.cpp search_test.cpp loader_regression_test.cpp traces_test.cpp
            precondition_prior_test.cpp refinement_test.cpp LIBS di_inference di_tasks)
# On the real stack: recorded demonstrations, strict TAMP solves of generated task problems.
di_add_test(inference_tamp_test SOURCES tamp_tester_test.cpp domain_inference_test.cpp LIBS di_inference di_tasks)
