di_add_test(core_test SOURCES data_dir_test.cpp files_test.cpp json_test.cpp strong_id_test.cpp
            LIBS di_core)
