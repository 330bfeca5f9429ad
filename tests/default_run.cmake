# The default run: `arcverify run` on the built-in grid must exit 0, and its report must show
# every method and every erratum.
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${EXE} run --out ${OUT} --jobs 2 RESULT_VARIABLE code
                OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}")
if(NOT code EQUAL 0)
  message(FATAL_ERROR "arcverify run exited ${code}:\n${err}")
endif()
file(READ ${OUT}/report.md report)
foreach(item closed_form paper_printed certified ipopt nlopt_slsqp nlopt_cobyla nlopt_mma
             nlopt_auglag nlopt_isres end-condition-power second-term-sign examples-missing-c
             strict-inequality)
  string(FIND "${report}" "${item}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "report.md does not show ${item}")
  endif()
endforeach()
foreach(f report.html results.csv summary.json junit.xml)
  if(NOT EXISTS ${OUT}/${f})
    message(FATAL_ERROR "${f} not written")
  endif()
endforeach()
