# The comparison against the reference, the checks' tolerances, the known-findings registry,
# and the selftest that plants faults in results to prove the checks catch them.
arcverify_library(compare SOURCES
  src/case_judgement.cpp
  src/checks.cpp
  src/comparison.cpp
  src/consistency.cpp
  src/method_statistics.cpp
  src/order_statistics.cpp
  src/row_checks.cpp
  src/rows_on_disk.cpp
  src/bound_checks.cpp
  src/known_findings.cpp
  src/selftest.cpp
  PUBLIC arcverify::methods arcverify::results
  PRIVATE fmt::fmt tomlplusplus::tomlplusplus)
