# The mathematics: problem, normalized form, trajectory, closed and printed forms, certified
# maximum and certified reference. Boost headers only; no optimizer, no file, no report.
arcverify_library(solver SOURCES
  src/problem.cpp
  src/result.cpp
  src/trajectory.cpp
  src/derived.cpp
  src/certified_max.cpp
  src/closed_form.cpp
  src/paper_printed.cpp
  src/certified.cpp
  src/errata.cpp
  src/physical_limit.cpp
  PUBLIC Boost::headers)
