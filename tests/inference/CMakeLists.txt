di_add_test(inference_test SOURCES domain_set_test.cpp domain_builder_test.cpp scores_test.cpp
            symbolic_tester_test.cpp search_test.cpp LIBS di_inference)
