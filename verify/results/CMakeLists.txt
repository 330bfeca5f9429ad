# The run records: a method's run (MethodResult: status, options, timing, claims), the result
# line (its fields, its document and reader, its writer as text), the manifest and the summary,
# the table of a run's output files, case ids, the one JSON-lines reader, atomic files, the
# build's git revision. Depends on solver only.
arcverify_library(results SOURCES
  src/method_result.cpp
  src/result_fields.cpp
  src/case_id.cpp
  src/result_line.cpp
  src/result_line_writer.cpp
  src/manifest.cpp
  src/summary.cpp
  src/run_outputs.cpp
  src/record_fields.cpp
  src/jsonl.cpp
  src/atomic_file.cpp
  src/output_directory.cpp
  src/shell_command.cpp
  PUBLIC arcverify::solver nlohmann_json::nlohmann_json
  PRIVATE fmt::fmt)

set(ARCVERIFY_GENERATED ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_custom_target(arcverify_git_revision
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR}
          -DOUT=${ARCVERIFY_GENERATED}/arcverify/results/git_revision.hpp
          -P ${CMAKE_CURRENT_SOURCE_DIR}/git_revision.cmake
  BYPRODUCTS ${ARCVERIFY_GENERATED}/arcverify/results/git_revision.hpp
  COMMENT "git revision")
add_dependencies(arcverify_results arcverify_git_revision)
target_include_directories(arcverify_results PUBLIC ${ARCVERIFY_GENERATED})
