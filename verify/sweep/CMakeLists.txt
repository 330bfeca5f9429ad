# Grid files, the worker pool, progress, resume, shards, manifests and merge.
add_library(arcverify_sweep
  src/grid.cpp
  src/grid_axis.cpp
  src/default_grid.cpp
  src/shard.cpp
  src/manifest.cpp
  src/done_set.cpp
  src/worker_pool.cpp
  src/progress.cpp
  src/sweep.cpp
  src/merge.cpp)
add_library(arcverify::sweep ALIAS arcverify_sweep)
target_include_directories(arcverify_sweep PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(arcverify_sweep
  PUBLIC arcverify::methods arcverify::results
  PRIVATE arcverify_warnings fmt::fmt tomlplusplus::tomlplusplus)
target_compile_definitions(arcverify_sweep PRIVATE ARCVERIFY_VERSION_STRING="${PROJECT_VERSION}")
