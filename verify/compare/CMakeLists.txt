# The comparison against the reference, the checks' tolerances, the known-findings registry,
# and the selftest that plants faults in results to prove the checks catch them.
add_library(arcverify_compare
  src/comparison.cpp
  src/known_findings.cpp
  src/selftest.cpp)
add_library(arcverify::compare ALIAS arcverify_compare)
target_include_directories(arcverify_compare PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(arcverify_compare
  PUBLIC arcverify::methods arcverify::results
  PRIVATE arcverify_warnings fmt::fmt tomlplusplus::tomlplusplus)
