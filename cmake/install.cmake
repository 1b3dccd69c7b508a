# cmake --install [--prefix P]: the executable, the layers' public headers and static libraries
# with exported targets DomainInfer::<layer> and DomainInferConfig.cmake, the estimators' libtorch
# module, the shipped data, and the Python package where Debian's Python finds it under the
# prefix.
include(CMakePackageConfigHelpers)

set(_di_package_layers core pddl planner world motion tamp tasks demo inference learning)
set(_di_package_targets)
foreach(layer ${_di_package_layers})
  set_target_properties(di_${layer} PROPERTIES EXPORT_NAME ${layer})
  list(APPEND _di_package_targets di_${layer})
  install(DIRECTORY ${DI_SOURCE_DIR}/src/${layer}/ DESTINATION ${DI_INSTALL_INCLUDEDIR}/${layer}
          FILES_MATCHING PATTERN "*.h")
endforeach()
install(TARGETS ${_di_package_targets} EXPORT DomainInferTargets
        ARCHIVE DESTINATION ${DI_INSTALL_LIBDIR})
install(TARGETS di_learning_torch LIBRARY DESTINATION ${DI_INSTALL_LIBDIR})
install(TARGETS domain-infer RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${DI_SOURCE_DIR}/data/ DESTINATION ${DI_INSTALL_DATADIR})
install(EXPORT DomainInferTargets NAMESPACE DomainInfer:: DESTINATION ${DI_INSTALL_CMAKEDIR})

set(DI_LEARNING_BACKEND_NAME ${CMAKE_SHARED_MODULE_PREFIX}di_learning_torch${CMAKE_SHARED_MODULE_SUFFIX})
configure_package_config_file(
  ${DI_SOURCE_DIR}/cmake/DomainInferConfig.cmake.in ${CMAKE_BINARY_DIR}/DomainInferConfig.cmake
  INSTALL_DESTINATION ${DI_INSTALL_CMAKEDIR}
  PATH_VARS DI_INSTALL_DATADIR DI_INSTALL_LIBDIR CMAKE_INSTALL_BINDIR)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/DomainInferConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/DomainInferConfig.cmake
              ${CMAKE_BINARY_DIR}/DomainInferConfigVersion.cmake
        DESTINATION ${DI_INSTALL_CMAKEDIR})

if(DI_PYTHON)
  # Debian's Python looks in <prefix>/lib/python3/dist-packages for /usr and in
  # <prefix>/lib/python3.X/dist-packages for /usr/local; any other prefix needs PYTHONPATH.
  if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
    set(_di_python_default lib/python3/dist-packages)
  else()
    set(_di_python_default
        lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages)
  endif()
  set(DI_INSTALL_PYTHONDIR ${_di_python_default} CACHE STRING
      "Where cmake --install puts the Python package domain_infer (relative to the prefix)")
  set(_di_package ${DI_INSTALL_PYTHONDIR}/domain_infer)
  install(TARGETS di_python LIBRARY DESTINATION ${_di_package})
  install(FILES ${DI_SOURCE_DIR}/src/python/domain_infer/__init__.py DESTINATION ${_di_package})
  # The installed package finds the data and the libtorch module relative to itself (so that the
  # prefix may move): domain_infer/__init__.py reads these paths.
  file(RELATIVE_PATH _di_to_data /${_di_package} /${DI_INSTALL_DATADIR})
  file(RELATIVE_PATH _di_to_lib /${_di_package} /${DI_INSTALL_LIBDIR})
  file(WRITE ${CMAKE_BINARY_DIR}/python-install/_install_paths.py
       "# Written by cmake/install.cmake: paths relative to this folder.\n"
       "DATA_DIR = \"${_di_to_data}\"\n"
       "LEARNING_BACKEND = \"${_di_to_lib}/${DI_LEARNING_BACKEND_NAME}\"\n")
  install(FILES ${CMAKE_BINARY_DIR}/python-install/_install_paths.py DESTINATION ${_di_package})
endif()
