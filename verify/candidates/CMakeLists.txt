# External candidates (docs/design.md §6): their specs, the table of declared ones, the protocol's
# messages, their processes and conversations. The only target that starts a candidate process.
# Between methods (a candidate is a method of the catalogue) and sweep.
arcverify_library(candidates SOURCES
  src/candidate_spec.cpp
  src/candidate_table.cpp
  src/candidate_protocol.cpp
  src/candidate_process.cpp
  src/candidate_session.cpp
  PUBLIC arcverify::methods arcverify::results arcverify::solver
  PRIVATE fmt::fmt nlohmann_json::nlohmann_json)
