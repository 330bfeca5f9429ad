# Shows that the clang_tidy test fires on a long function: writes a function whose body has
# LINES lines and runs clang-tidy on it with the repository's .clang-tidy. EXPECT is "fire" (a
# finding, clang-tidy fails) or "quiet" (no finding). Fails when clang-tidy does otherwise.
set(file ${OUT_DIR}/function_of_${LINES}_lines.cpp)
set(body "")
# LINES counts every line of the function, from its signature to its closing brace.
math(EXPR statements "${LINES} - 3")
foreach(i RANGE 1 ${statements})
  string(APPEND body "  x += ${i};\n")
endforeach()
file(WRITE ${file} "int long_function(int x) {\n${body}  return x;\n}\n")
execute_process(COMMAND ${CLANG_TIDY} --config-file=${CONFIG} ${file} -- -std=c++20
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(EXPECT STREQUAL "fire" AND rc EQUAL 0)
  message(FATAL_ERROR "clang-tidy passed a function of ${LINES} lines:\n${out}")
elseif(EXPECT STREQUAL "quiet" AND NOT rc EQUAL 0)
  message(FATAL_ERROR "clang-tidy refused a function of ${LINES} lines:\n${out}${err}")
endif()
string(FIND "${out}" "readability-function-size" at)
if(EXPECT STREQUAL "fire" AND at EQUAL -1)
  message(FATAL_ERROR "clang-tidy failed, but not on the function's size:\n${out}${err}")
endif()
message(STATUS "function of ${LINES} lines: clang-tidy ${EXPECT}s as it should")
