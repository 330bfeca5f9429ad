# The mathematics: problem, normalized form, trajectory, closed and printed forms, certified
# maximum and certified reference; the general polynomial family and the physical limit
# (docs/design.md §2.9, §2.10). Boost and Eigen headers only; no optimizer, no file, no report.
arcverify_library(solver SOURCES
  src/problem.cpp
  src/active_bound.cpp
  src/trajectory.cpp
  src/derived.cpp
  src/certified_max.cpp
  src/accel_rounding.cpp
  src/closed_form.cpp
  src/paper_printed.cpp
  src/certified.cpp
  src/errata.cpp
  src/physical_limit.cpp
  src/general_poly.cpp
  src/general_max.cpp
  PUBLIC Boost::headers Eigen3::Eigen)
