# The fuzz smoke: builds the libFuzzer targets with clang in a tree of its own, then runs each
# for SECONDS from the seed corpus (tests/fuzz/corpus/NAME; new inputs go to a scratch corpus in
# the tree, the seeds stay as they are). A crash, a sanitizer report, an uncaught exception, a
# leak or a timeout fails it, and the input that did is kept as BIN/crash-NAME-*.
#   cmake -DSRC=<source> -DBIN=<tree> -DSECONDS=20 [-DSEED=1] -P smoke.cmake
include(${CMAKE_CURRENT_LIST_DIR}/../run_step.cmake)
if(NOT DEFINED SEED)
  set(SEED 1)
endif()

find_program(CLANGXX clang++ REQUIRED)
find_program(CLANG clang REQUIRED)
run_step(fuzz ${CMAKE_COMMAND} -S ${SRC} -B ${BIN} -DCMAKE_CXX_COMPILER=${CLANGXX}
    -DCMAKE_C_COMPILER=${CLANG} -DARCVERIFY_FUZZ=ON
    -DARCVERIFY_BUILD_TESTS=OFF -DARCVERIFY_BUILD_BENCHMARKS=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1)
run_step(fuzz ${CMAKE_COMMAND} --build ${BIN} -j2 --target fuzz_targets)

foreach(name grid results manifest registry candidate)
  set(scratch ${BIN}/corpus-${name})
  file(REMOVE_RECURSE ${scratch})
  file(MAKE_DIRECTORY ${scratch})
  message("fuzz: fuzz_${name} for ${SECONDS} s, seed ${SEED}")
  run_step(fuzz ${BIN}/tests/fuzz/fuzz_${name} ${scratch} ${SRC}/tests/fuzz/corpus/${name}
      -max_total_time=${SECONDS} -seed=${SEED} -timeout=10 -rss_limit_mb=2048 -print_final_stats=1
      -artifact_prefix=${BIN}/crash-${name}-)
endforeach()
message("fuzz: every target ran ${SECONDS} s (seed ${SEED}) without a finding")
