# The optimizers, the method registry, and (later) grid, sweep and comparison. Ipopt and NLopt
# headers appear only in their adapters' sources.
add_library(arcverify_verify
  src/registry.cpp
  src/json_io.cpp
  src/optimizers.cpp
  src/formulation.cpp
  src/exchange.cpp
  src/ipopt_adapter.cpp
  src/nlopt_adapter.cpp
  src/grid.cpp
  src/sweep.cpp
  src/progress.cpp
  src/merge.cpp
  src/fault_methods.cpp
  src/comparison.cpp
  src/selftest.cpp)
add_library(arcverify::verify ALIAS arcverify_verify)

set(ARCVERIFY_GENERATED ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_custom_target(arcverify_git_revision
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR}
          -DOUT=${ARCVERIFY_GENERATED}/arcverify/verify/git_revision.hpp
          -P ${CMAKE_CURRENT_SOURCE_DIR}/git_revision.cmake
  BYPRODUCTS ${ARCVERIFY_GENERATED}/arcverify/verify/git_revision.hpp
  COMMENT "git revision")
add_dependencies(arcverify_verify arcverify_git_revision)
target_include_directories(arcverify_verify PUBLIC ${ARCVERIFY_GENERATED})
target_compile_definitions(arcverify_verify PRIVATE ARCVERIFY_VERSION_STRING="${PROJECT_VERSION}")
target_include_directories(arcverify_verify PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(arcverify_verify
  PUBLIC arcverify::solver nlohmann_json::nlohmann_json
  PRIVATE arcverify_warnings PkgConfig::IPOPT NLopt::nlopt fmt::fmt tomlplusplus::tomlplusplus)

