# The method catalogue, the shared formulation, the exchange method, and the Ipopt and NLopt
# adapters: the only target that includes Ipopt or NLopt headers.
add_library(arcverify_methods
  src/catalogue.cpp
  src/method_options.cpp
  src/method_tolerances.cpp
  src/exchange_options.cpp
  src/formulation.cpp
  src/exchange.cpp
  src/ipopt_adapter.cpp
  src/nlopt_adapter.cpp
  src/library_versions.cpp)
add_library(arcverify::methods ALIAS arcverify_methods)
target_include_directories(arcverify_methods PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(arcverify_methods
  PUBLIC arcverify::solver
  PRIVATE arcverify_warnings PkgConfig::IPOPT NLopt::nlopt fmt::fmt)
