# The optimizers, the method registry, and (later) grid, sweep and comparison. Ipopt and NLopt
# headers appear only in their adapters' sources.
add_library(arcverify_verify
  src/registry.cpp
  src/json_io.cpp
  src/optimizers.cpp
  src/formulation.cpp
  src/exchange.cpp
  src/ipopt_adapter.cpp
  src/nlopt_adapter.cpp)
add_library(arcverify::verify ALIAS arcverify_verify)
target_include_directories(arcverify_verify PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(arcverify_verify
  PUBLIC arcverify::solver nlohmann_json::nlohmann_json
  PRIVATE arcverify_warnings PkgConfig::IPOPT NLopt::nlopt fmt::fmt)

add_subdirectory(cli)
