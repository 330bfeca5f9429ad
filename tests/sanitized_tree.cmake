# The sanitized tree, built beside the main tree: clang with ASan + UBSan on every target (any
# report fatal) and the libraries instrumented for libFuzzer (ARCVERIFY_FUZZ), the tests and the
# fuzz targets in one tree. The sanitized fast tests (sanitized.cmake) and the fuzz smoke
# (fuzz/smoke.cmake) both run in it, so CI builds it once. Incremental: a built tree is only
# brought up to date.
#   cmake -DSRC=<source> -DBIN=<tree> -P sanitized_tree.cmake
include(${CMAKE_CURRENT_LIST_DIR}/run_step.cmake)

find_program(CLANGXX clang++ REQUIRED)
find_program(CLANG clang REQUIRED)
run_step(sanitized_tree ${CMAKE_COMMAND} -S ${SRC} -B ${BIN} -DCMAKE_CXX_COMPILER=${CLANGXX}
    -DCMAKE_C_COMPILER=${CLANG} -DARCVERIFY_FUZZ=ON -DARCVERIFY_BUILD_BENCHMARKS=OFF
    -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1)
run_step(sanitized_tree ${CMAKE_COMMAND} --build ${BIN} -j2)
message("sanitized_tree: ${BIN} built (clang, ASan + UBSan, libFuzzer coverage)")
