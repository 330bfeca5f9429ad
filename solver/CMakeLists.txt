# The mathematics: problem, normalized form, trajectory, closed and printed forms, certified
# maximum and certified reference. Boost headers only; no optimizer, no file, no report.
add_library(arcverify_solver
  src/problem.cpp
  src/result.cpp
  src/trajectory.cpp
  src/derived.cpp
  src/certified_max.cpp
  src/closed_form.cpp
  src/paper_printed.cpp
  src/certified.cpp
  src/errata.cpp)
add_library(arcverify::solver ALIAS arcverify_solver)
target_include_directories(arcverify_solver PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(arcverify_solver PUBLIC Boost::headers
                                       PRIVATE arcverify_warnings)
