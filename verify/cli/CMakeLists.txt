# The `arcverify` command line, on top of everything.
add_executable(arcverify main.cpp solve_command.cpp sweep_command.cpp report_command.cpp)
target_link_libraries(arcverify PRIVATE arcverify::reports arcverify::verify CLI11::CLI11 fmt::fmt arcverify_warnings)
target_compile_definitions(arcverify PRIVATE ARCVERIFY_VERSION="${PROJECT_VERSION}")
set_target_properties(arcverify PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
