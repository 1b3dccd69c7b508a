di_add_test(core_test SOURCES data_dir_test.cpp files_test.cpp io_plan_test.cpp json_test.cpp
            names_test.cpp strong_id_test.cpp enum_names_test.cpp timer_test.cpp
            LIBS di_core rapidcheck rapidcheck_gtest)
