di_add_test(planner_test SOURCES grounding_test.cpp search_test.cpp search_parts_test.cpp
            properties_test.cpp limits_test.cpp
            LIBS di_planner rapidcheck rapidcheck_gtest)
