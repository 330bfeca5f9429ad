# For the -P scripts of the tests: run_step(LABEL COMMAND...) runs a command and stops the script
# with an error naming LABEL, the exit code and the command when it fails.
function(run_step label)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${label}: failed (${rc}): ${ARGN}")
  endif()
endfunction()
