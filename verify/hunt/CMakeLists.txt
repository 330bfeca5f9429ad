# The hunt (docs/design.md §4.10): a seeded search of a grid's box for each method's worst case.
# Above sweep (its worker pool and grids) and compare (the table of checks as a badness); below
# reports, which writes its page and its reproduce commands.
arcverify_library(hunt SOURCES
  src/hunt_box.cpp
  src/badness.cpp
  src/phases.cpp
  src/evaluator.cpp
  src/shrink.cpp
  src/hunt.cpp
  src/hunt_series.cpp
  PUBLIC arcverify::sweep arcverify::compare arcverify::results
  PRIVATE fmt::fmt)
