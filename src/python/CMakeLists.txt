# The Python module domain_infer (pybind11, DESIGN.md layer `python`): the package folder
# ${CMAKE_BINARY_DIR}/python/domain_infer holds __init__.py and the extension _core, so that
#   PYTHONPATH=build/python /usr/bin/python3 -c "import domain_infer"
# works from the build tree. Built for Debian's interpreter (DI_PYTHON_EXECUTABLE, found in the
# top-level CMakeLists.txt): the python3 first on PATH may be another one, which sees neither
# python3-numpy nor python3-pytest.

set(DI_PYTHON_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/domain_infer)
# NO_EXTRAS: no link-time optimisation of the whole stack into the module (minutes of linking).
pybind11_add_module(di_python MODULE NO_EXTRAS module.cpp errors.cpp values.cpp calls.cpp)
set_target_properties(di_python PROPERTIES OUTPUT_NAME _core
                                           LIBRARY_OUTPUT_DIRECTORY ${DI_PYTHON_PACKAGE_DIR})
target_include_directories(di_python PRIVATE ${DI_SOURCE_DIR}/src)
set(_di_python_libraries di_learning di_inference di_tasks di_demo di_tamp di_motion di_world
                         di_planner di_pddl di_cli_errors di_core)
target_link_libraries(di_python PRIVATE ${_di_python_libraries})
# The layers' symbols stay inside the module.
target_link_options(di_python PRIVATE -Wl,--exclude-libs,ALL)
# Those static libraries go into a shared object: position-independent code, without semantic
# interposition so that calls within a library are still inlined (as in the executables'
# position-independent code). The other libraries and the programs keep their flags.
foreach(library ${_di_python_libraries})
  set_target_properties(${library} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${library} PRIVATE -fno-semantic-interposition)
  endif()
endforeach()
# Copied at configure time (and again whenever it changes).
configure_file(domain_infer/__init__.py ${DI_PYTHON_PACKAGE_DIR}/__init__.py COPYONLY)
