# The fuzz smoke: runs each libFuzzer target of the sanitized tree (sanitized_tree.cmake builds
# them, with the tests) for SECONDS from the seed corpus (tests/fuzz/corpus/NAME; new inputs go
# to a scratch corpus in the tree, the seeds stay as they are). A crash, a sanitizer report, an
# uncaught exception, a leak or a timeout fails it, and the input that did is kept as
# BIN/crash-NAME-*.
#   cmake -DSRC=<source> -DBIN=<tree> -DSECONDS=20 [-DSEED=1] -P smoke.cmake
include(${CMAKE_CURRENT_LIST_DIR}/../run_step.cmake)
if(NOT DEFINED SEED)
  set(SEED 1)
endif()
if(NOT EXISTS ${BIN}/tests/fuzz/fuzz_grid)
  message(FATAL_ERROR "fuzz: ${BIN} has no fuzz targets (tests/sanitized_tree.cmake builds them)")
endif()

foreach(name grid results manifest registry candidate problem)
  set(scratch ${BIN}/corpus-${name})
  file(REMOVE_RECURSE ${scratch})
  file(MAKE_DIRECTORY ${scratch})
  message("fuzz: fuzz_${name} for ${SECONDS} s, seed ${SEED}")
  run_step(fuzz ${BIN}/tests/fuzz/fuzz_${name} ${scratch} ${SRC}/tests/fuzz/corpus/${name}
      -max_total_time=${SECONDS} -seed=${SEED} -timeout=10 -rss_limit_mb=2048 -print_final_stats=1
      -artifact_prefix=${BIN}/crash-${name}-)
endforeach()
message("fuzz: every target ran ${SECONDS} s (seed ${SEED}) without a finding")
