# The method catalogue, the shared formulation, the exchange method, and the Ipopt and NLopt
# adapters: the only target that includes Ipopt or NLopt headers. External candidates are
# verify/candidates, above it.
arcverify_library(methods SOURCES
  src/catalogue.cpp
  src/method_takes.cpp
  src/interval_verdict.cpp
  src/method_options.cpp
  src/method_tolerances.cpp
  src/exchange_options.cpp
  src/formulation.cpp
  src/exchange.cpp
  src/coarse_cpu_clock.cpp
  src/dense_kkt_solver.cpp
  src/ipopt_session.cpp
  src/ipopt_adapter.cpp
  src/general_formulation.cpp
  src/general_exchange.cpp
  src/general_ipopt.cpp
  src/general_slsqp.cpp
  src/best_possible_methods.cpp
  src/limit_transcription.cpp
  src/nlopt_callbacks.cpp
  src/nlopt_driver.cpp
  src/nlopt_methods.cpp
  src/nlopt_algorithms.cpp
  src/library_versions.cpp
  src/named_variant.cpp
  PUBLIC arcverify::solver arcverify::results
  PRIVATE PkgConfig::IPOPT LAPACK::LAPACK NLopt::nlopt fmt::fmt arcverify::proof
          nlohmann_json::nlohmann_json)
