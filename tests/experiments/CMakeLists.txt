# The domain search on every basic task with the full TAMP stack (about a minute in Release; too
# slow for the sanitizer run, hence "slow").
di_add_test(experiments_test SOURCES inference_benchmark_test.cpp generalisation_test.cpp
            LIBS di_experiments LABEL slow)
# The pose-track benchmark's target (bench tracks): 27 noisy tracks, segmented and inferred from.
di_add_test(track_benchmark_test SOURCES track_benchmark_test.cpp LIBS di_experiments LABEL slow)
# The behaviour-cloning benchmark on a small grid with the shipped policies (bench bc).
di_add_test(bc_benchmark_test SOURCES bc_benchmark_test.cpp LIBS di_experiments)
# The evaluation's cells, the cell runner (threads, and ranks over an in-process channel), results@1
# files, CSV, figures and the report; the evaluation session (its folder, resume, a stop).
di_add_test(evaluation_test SOURCES evaluation_test.cpp evaluation_session_test.cpp LIBS di_experiments
            rapidcheck rapidcheck_gtest)
# AMLGym's metrics on hand-checked cases, and bench amlgym on the sample in tests/data/amlgym.
di_add_test(amlgym_benchmark_test SOURCES amlgym_benchmark_test.cpp LIBS di_experiments)
# The same on the five AMLGym domains of ../shared (skipped without them): issue 27's targets.
di_add_test(amlgym_shared_test SOURCES amlgym_shared_test.cpp LIBS di_experiments LABEL slow)
