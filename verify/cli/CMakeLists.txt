# The `arcverify` command line, on top of everything: a library (so that a test program can run
# it with methods of its own) and the executable.
add_library(arcverify_cli
  cli.cpp
  solve_command.cpp
  solve_check.cpp
  sweep_command.cpp
  sweep_settings.cpp
  merge_command.cpp
  report_command.cpp
  run_command.cpp
  paper_command.cpp
  selftest_command.cpp
  history_command.cpp
  history_compare_command.cpp
  history_publish_command.cpp
  bundle_command.cpp
  reproduce_command.cpp
  checks_command.cpp
  options_command.cpp
  hunt_command.cpp
  out_policy.cpp

  solve_case.cpp
  bash_completion.cpp
  completion_command.cpp)
add_library(arcverify::cli ALIAS arcverify_cli)
target_include_directories(arcverify_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(arcverify_cli
  PUBLIC arcverify::reports arcverify::verify CLI11::CLI11
  PRIVATE fmt::fmt arcverify_warnings)
target_compile_definitions(arcverify_cli PRIVATE ARCVERIFY_VERSION="${PROJECT_VERSION}")

add_executable(arcverify main.cpp)
target_link_libraries(arcverify PRIVATE arcverify::cli arcverify_warnings)
set_target_properties(arcverify PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
