find_package(Boost 1.74 REQUIRED COMPONENTS unit_test_framework)

# One Boost.Test program per suite; CTest runs each with its small default family. Larger
# families: build/tests/test_solver -- --count 100000 --seed 7
function(arcverify_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN} Boost::unit_test_framework arcverify_warnings)
  target_compile_definitions(${name} PRIVATE BOOST_TEST_DYN_LINK
                                             ARCVERIFY_EXE="$<TARGET_FILE:arcverify>"
                                             ARCVERIFY_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  add_test(NAME ${name} COMMAND ${name} --color_output=no --log_level=message)
endfunction()

arcverify_test(test_solver arcverify::solver)
arcverify_test(test_cli arcverify::verify)
add_dependencies(test_cli arcverify)
arcverify_test(test_optimizers arcverify::verify)
arcverify_test(test_sweep arcverify::verify)
add_dependencies(test_sweep arcverify)
add_dependencies(test_optimizers arcverify)
# `arcverify` with test-only methods that crash and hang: a program of the tests, not a switch in
# the shipping binary.
add_executable(arcverify_with_faults fault_methods.cpp)
target_link_libraries(arcverify_with_faults PRIVATE arcverify::cli arcverify_warnings)
add_dependencies(test_sweep arcverify_with_faults)
target_compile_definitions(test_sweep PRIVATE
                           ARCVERIFY_WITH_FAULTS_EXE="$<TARGET_FILE:arcverify_with_faults>")
arcverify_test(test_reports arcverify::verify)
add_dependencies(test_reports arcverify)

# The README's main job on the built-in default grid (2,160 cases x 9 methods, ~1 minute on
# 2 cores): a clean run must exit 0 with every method and every erratum in the report.
add_test(NAME default_run
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:arcverify>
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/default_run -P ${CMAKE_CURRENT_SOURCE_DIR}/default_run.cmake)
set_tests_properties(default_run PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE LABELS long)

# Formatting is part of the test run: any diff against .clang-format fails it.
find_program(ARCVERIFY_CLANG_FORMAT clang-format)
if(ARCVERIFY_CLANG_FORMAT)
  file(GLOB_RECURSE ARCVERIFY_SOURCES CONFIGURE_DEPENDS
       ${CMAKE_SOURCE_DIR}/solver/*.cpp ${CMAKE_SOURCE_DIR}/solver/*.hpp
       ${CMAKE_SOURCE_DIR}/verify/*.cpp ${CMAKE_SOURCE_DIR}/verify/*.hpp
       ${CMAKE_SOURCE_DIR}/reports/*.cpp ${CMAKE_SOURCE_DIR}/reports/*.hpp
       ${CMAKE_SOURCE_DIR}/tests/*.cpp ${CMAKE_SOURCE_DIR}/tests/*.hpp
       ${CMAKE_SOURCE_DIR}/bench/*.cpp)
  add_test(NAME clang_format
           COMMAND ${ARCVERIFY_CLANG_FORMAT} --dry-run --Werror ${ARCVERIFY_SOURCES}
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
endif()
