# The domain search on every basic task with the full TAMP stack (about a minute in Release; too
# slow for the sanitizer run, hence "slow").
di_add_test(experiments_test SOURCES inference_benchmark_test.cpp generalisation_test.cpp
            LIBS di_experiments LABEL slow)
