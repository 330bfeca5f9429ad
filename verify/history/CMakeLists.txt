# The history of runs (docs/design.md §7): the SQLite store, step detection, the trend.
arcverify_library(history SOURCES
  src/sqlite.cpp
  src/schema.cpp
  src/history_store.cpp
  src/step_detection.cpp
  src/trend.cpp
  src/run_comparison.cpp
  PUBLIC arcverify::results
  PRIVATE SQLite::SQLite3)
