# cmake --install into a fresh prefix, then a consumer project built against it with
# find_package(DomainInfer) (plan a PDDL problem, infer a domain from a shipped demonstration) and
# the installed Python package imported by Debian's Python. About a minute: "slow".
if(NOT DI_PYTHON)
  set(DI_INSTALL_PYTHONDIR "")
endif()
add_test(NAME install_consumer
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/install-test
                 -DCONSUMER=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 -DPYTHON=${DI_PYTHON_EXECUTABLE} -DLIBDIR=${DI_INSTALL_LIBDIR}
                 -DDATADIR=${DI_INSTALL_DATADIR} -DPYTHONDIR=${DI_INSTALL_PYTHONDIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake)
set_tests_properties(install_consumer PROPERTIES LABELS slow TIMEOUT 600)
