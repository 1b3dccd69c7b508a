# End-to-end checks of the domain-infer executable: exit statuses, JSON output, error messages.
di_add_test(cli_test SOURCES cli_test.cpp hardening_test.cpp bc_cli_test.cpp LIBS di_planner di_core)
add_dependencies(cli_test domain-infer)
di_add_test(track_cli_test SOURCES track_cli_test.cpp LIBS di_core)
add_dependencies(track_cli_test domain-infer)
# The exception -> exit status mapping alone: its one source compiled in (the executable has no
# library to link).
di_add_test(exit_status_test SOURCES exit_status_test.cpp ${DI_SOURCE_DIR}/src/cli/exit_status.cpp
            LIBS di_core)
