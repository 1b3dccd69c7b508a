# cmake -DBUILD_DIR=... -DWORK=... -DCONSUMER=... -DPYTHON=... -DLIBDIR=... -DDATADIR=...
#       -DPYTHONDIR=... -P install_test.cmake
# Installs the build tree to a fresh prefix under WORK, builds the consumer project against it with
# find_package(DomainInfer) and runs it on the installed data; then imports the installed Python
# package with Debian's Python and checks that it finds the installed data by itself.
function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${what} failed (${status}):\n${out}\n${err}")
  endif()
  set(run_output "${out}" PARENT_SCOPE)
endfunction()

set(prefix ${WORK}/prefix)
file(REMOVE_RECURSE ${WORK})
run("cmake --install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
foreach(f bin/domain-infer lib/cmake/DomainInfer/DomainInferConfig.cmake
          include/domain-infer/planner/planner.h ${LIBDIR}/libdi_learning_torch.so
          ${DATADIR}/models/relevance.pt ${DATADIR}/domains/stacking.pddl
          ${PYTHONDIR}/domain_infer/__init__.py)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "not installed: ${prefix}/${f}")
  endif()
endforeach()

run("configuring the consumer" ${CMAKE_COMMAND} -S ${CONSUMER} -B ${WORK}/build -G Ninja
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${prefix})
run("building the consumer" ${CMAKE_COMMAND} --build ${WORK}/build)
# The installed files only: the data and the libtorch module under the prefix.
set(installed_env DI_DATA_DIR=${prefix}/${DATADIR}
                  DI_LEARNING_BACKEND=${prefix}/${LIBDIR}/libdi_learning_torch.so)
run("the consumer" ${CMAKE_COMMAND} -E env ${installed_env} ${WORK}/build/consumer
    ${prefix}/${DATADIR}/pddl/blocksworld ${prefix}/${DATADIR}/demos/stacking-n3-s0.json)
if(NOT run_output MATCHES "plan: solved" OR NOT run_output MATCHES "infer: solved"
   OR NOT run_output MATCHES "data: ${prefix}/${DATADIR}")
  message(FATAL_ERROR "the consumer's output:\n${run_output}")
endif()
message(STATUS "consumer:\n${run_output}")

run("the installed executable" ${CMAKE_COMMAND} -E env ${installed_env} ${prefix}/bin/domain-infer
    plan ${prefix}/${DATADIR}/pddl/blocksworld/domain.pddl
    ${prefix}/${DATADIR}/pddl/blocksworld/p5.pddl)

# The Python package alone, with no DI_ variable set: it finds the installed data beside it.
if(PYTHONDIR)
  set(data ${prefix}/${DATADIR})
  run("the installed Python package" ${CMAKE_COMMAND} -E env --unset=DI_DATA_DIR
      --unset=DI_LEARNING_BACKEND PYTHONPATH=${prefix}/${PYTHONDIR} ${PYTHON} -c
      "import os, domain_infer as di
real = os.path.realpath
assert real(di.__file__).startswith(real('${prefix}')), di.__file__
assert real(di.data_dir()) == real('${data}'), di.data_dir()
print(di.predict(demos=['${data}/demos/stacking-n3-s0.json'])['predicates']['on'])")
  message(STATUS "installed Python package: predict gives on = ${run_output}")
endif()
