di_add_test(core_test SOURCES files_test.cpp json_test.cpp LIBS di_core)
