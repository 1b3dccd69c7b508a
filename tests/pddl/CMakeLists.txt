di_add_test(pddl_parser_test SOURCES parser_test.cpp LIBS di_pddl)
di_add_test(pddl_malformed_test SOURCES malformed_test.cpp LIBS di_pddl)
di_add_test(pddl_ipc_test SOURCES ipc_test.cpp LIBS di_pddl)
di_add_test(pddl_validator_test SOURCES validator_test.cpp LIBS di_pddl)
di_add_test(pddl_roundtrip_property_test SOURCES roundtrip_property_test.cpp
            LIBS di_pddl rapidcheck rapidcheck_gtest)
di_add_test(pddl_trace_test SOURCES trace_test.cpp LIBS di_pddl)
