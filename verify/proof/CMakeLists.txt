# Proofs in ball arithmetic (Arb, Debian's libflint-arb-dev) of what the solver computes in
# doubles: the certified reference's interval and the general family's bracket. Depends on
# solver only; methods asks it.
find_path(ARB_INCLUDE_DIR arb.h REQUIRED)
find_library(ARB_LIBRARY NAMES flint-arb arb REQUIRED)
find_library(FLINT_LIBRARY NAMES flint REQUIRED)
arcverify_library(proof SOURCES
  src/ball.cpp
  src/interval_proof.cpp
  src/general_feasibility.cpp
  src/dual_bound.cpp
  PUBLIC arcverify::solver
  PRIVATE ${ARB_LIBRARY} ${FLINT_LIBRARY} fmt::fmt)
target_include_directories(arcverify_proof PRIVATE ${ARB_INCLUDE_DIR})
