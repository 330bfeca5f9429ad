# CTest: `cmake --install` the tree into a scratch prefix, then configure, build and run the
# consumer in tests/install/consumer against it (find_package(arcverify)).
# Usage: cmake -DBUILD=<build tree> -DSRC=<source tree> -DWORK=<scratch dir> -P install_consumer.cmake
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
