# The fast tests again in the sanitized tree (sanitized_tree.cmake: ASan + UBSan, built by the
# test sanitized_tree before this one). It fails on a failing test and on any sanitizer report:
# the reports go to files (log_path), so one from a worker or a child process is seen too.
#   cmake -DBIN=<tree> -DCTEST=<ctest> -P sanitized.cmake
if(NOT EXISTS ${BIN}/CTestTestfile.cmake)
  message(FATAL_ERROR "sanitized: ${BIN} is not a built tree (tests/sanitized_tree.cmake builds it)")
endif()

set(logs ${BIN}/sanitizer-logs)
file(REMOVE_RECURSE ${logs})
file(MAKE_DIRECTORY ${logs})
set(ENV{ASAN_OPTIONS} "log_path=${logs}/asan:detect_leaks=1:halt_on_error=1")
set(ENV{UBSAN_OPTIONS} "log_path=${logs}/ubsan:print_stacktrace=1:halt_on_error=1")
execute_process(COMMAND ${CTEST} --test-dir ${BIN} -L fast -j2 --output-on-failure
                RESULT_VARIABLE tests)
file(GLOB reports ${logs}/*)
foreach(report ${reports})
  file(READ ${report} text)
  message("${report}:\n${text}")
endforeach()
list(LENGTH reports count)
if(count GREATER 0)
  message(FATAL_ERROR "sanitized: ${count} sanitizer report(s), above")
endif()
if(NOT tests EQUAL 0)
  message(FATAL_ERROR "sanitized: the fast tests failed under ASan + UBSan")
endif()
message("sanitized: the fast tests pass under ASan + UBSan with no report")
