# End-to-end checks of the domain-infer executable: exit statuses, JSON output, error messages.
di_add_test(cli_test SOURCES cli_test.cpp hardening_test.cpp reliability_test.cpp bc_cli_test.cpp
            amlgym_cli_test.cpp
            LIBS di_planner di_core)
add_dependencies(cli_test domain-infer)
di_add_test(track_cli_test SOURCES track_cli_test.cpp LIBS di_core)
add_dependencies(track_cli_test domain-infer)
# A new task from a task file, end to end: generate, record, infer (from --task FILE and from
# import-problem's validation problems), solve at 9 objects.
di_add_test(task_cli_test SOURCES task_cli_test.cpp LIBS di_core)
add_dependencies(task_cli_test domain-infer)
# The exception -> exit status mapping alone (its own small library).
di_add_test(exit_status_test SOURCES exit_status_test.cpp LIBS di_cli_errors)
# evaluate end to end: files that agree, the report in headless Chromium, the same rows with 1 and 2
# threads and under mpirun -np 2, --resume after a kill, a corrupt results.json refused.
di_add_test(evaluate_cli_test SOURCES evaluate_cli_test.cpp LIBS di_experiments di_core PkgConfig::CAIRO)
add_dependencies(evaluate_cli_test domain-infer)
# Every subcommand's declared path flags walked: each input as each output is refused before work.
di_add_test(io_plan_cli_test SOURCES io_plan_cli_test.cpp LIBS di_cli)
add_dependencies(io_plan_cli_test domain-infer)
