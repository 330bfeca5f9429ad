# CTest: `cmake --install` the tree into a scratch prefix, then configure, build and run the
# consumer in tests/install/consumer against it (find_package(arcverify)).
# Then the rest of what it installs: the bash completion, the man page (MAN_PAGE true: help2man
# was found) and the Python package, imported from the prefix with PYTHONPATH (PYTHON: the
# interpreter, empty when the module is not built; PYTHON_DIR: its directory under the prefix).
# Usage: cmake -DBUILD=<build tree> -DSRC=<source tree> -DWORK=<scratch dir>
#              [-DPYTHON=<python3> -DPYTHON_DIR=<dir>] [-DMAN_PAGE=ON] -P install_consumer.cmake
file(REMOVE_RECURSE ${WORK})
function(step)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  message(STATUS "${out}")
endfunction()
step(${CMAKE_COMMAND} --install ${BUILD} --prefix ${WORK}/prefix)
foreach(f bin/arcverify include/arcverify/solver/certified.hpp)
  if(NOT EXISTS ${WORK}/prefix/${f})
    message(FATAL_ERROR "cmake --install did not put ${f} in place")
  endif()
endforeach()
foreach(f arcverifyConfig.cmake arcverifyConfigVersion.cmake arcverifyTargets.cmake
          libarcverify_solver.a)
  file(GLOB_RECURSE found ${WORK}/prefix/*/${f})
  if(NOT found)
    message(FATAL_ERROR "cmake --install did not put ${f} in place")
  endif()
endforeach()
step(${CMAKE_COMMAND} -S ${SRC}/tests/install/consumer -B ${WORK}/consumer
     -DCMAKE_PREFIX_PATH=${WORK}/prefix -DCMAKE_BUILD_TYPE=Release)
step(${CMAKE_COMMAND} --build ${WORK}/consumer)
step(${WORK}/consumer/consumer)

set(installed share/bash-completion/completions/arcverify)
if(MAN_PAGE)
  list(APPEND installed share/man/man1/arcverify.1)
endif()
if(PYTHON)
  list(APPEND installed ${PYTHON_DIR}/arcverify/__init__.py ${PYTHON_DIR}/arcverify/candidate.py)
endif()
foreach(f ${installed})
  if(NOT EXISTS ${WORK}/prefix/${f})
    message(FATAL_ERROR "cmake --install did not put ${f} in place")
  endif()
endforeach()
if(PYTHON)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${WORK}/prefix/${PYTHON_DIR}
                          ${PYTHON} -c
                          "import arcverify; r = arcverify.solve(5, 5, 1, 1, methods=['closed_form'])[0]; assert arcverify.__file__.startswith('${WORK}/prefix/'), arcverify.__file__; print(r['s_max'])"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "the installed Python module does not import from the prefix: ${err}")
  endif()
  message(STATUS "the installed module's closed_form s_max of (5, 5, 1, 1): ${out}")
endif()
