# Grid files, the worker pool, progress, resume, shards, manifests and merge.
arcverify_library(sweep SOURCES
  src/grid.cpp
  src/grid_axis.cpp
  src/grid_candidates.cpp
  src/default_grid.cpp
  src/shard.cpp
  src/manifest.cpp
  src/directory_lock.cpp
  src/done_set.cpp
  src/worker_pool.cpp
  src/progress.cpp
  src/sweep.cpp
  src/merge.cpp
  src/pool_rows.cpp
  PUBLIC arcverify::methods arcverify::candidates arcverify::results
  PRIVATE fmt::fmt tomlplusplus::tomlplusplus arcverify::proof)
target_compile_definitions(arcverify_sweep PRIVATE ARCVERIFY_VERSION_STRING="${PROJECT_VERSION}")
