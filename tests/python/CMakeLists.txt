# pytest over the Python module (src/python), one ctest test per file, run with Debian's
# interpreter (DI_PYTHON_EXECUTABLE) on the build tree's package. test_errors compares every error
# with the CLI's, so it runs the executable too. Label "python": they need a build with the module,
# which the sanitized one is not.
set(_di_python_env "PYTHONPATH=${CMAKE_BINARY_DIR}/python" "PYTHONDONTWRITEBYTECODE=1"
                   "DI_CLI=$<TARGET_FILE:domain-infer>" "DI_SOURCE_DIR=${DI_SOURCE_DIR}")
foreach(name values calls errors)
  add_test(NAME python_${name}
           COMMAND ${DI_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/test_${name}.py)
  set_tests_properties(python_${name} PROPERTIES ENVIRONMENT "${_di_python_env}" LABELS python)
endforeach()
# The README's example end to end (record, infer, solve at 9 objects): seconds, hence "slow".
add_test(NAME python_example
         COMMAND ${DI_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider
                 ${CMAKE_CURRENT_SOURCE_DIR}/test_example.py)
set_tests_properties(python_example PROPERTIES ENVIRONMENT "${_di_python_env}" LABELS slow)
