# libFuzzer targets (ARCVERIFY_FUZZ, clang only): each reader of untrusted input, and the
# problem validator against its oracle in logarithms (fuzz_problem). The smoke run
# in CI is tests/fuzz/smoke.cmake; a long run of one target, from the build tree:
#   build/fuzz/tests/fuzz/fuzz_grid -max_total_time=3600 CORPUS_DIR tests/fuzz/corpus/grid
foreach(target grid results manifest registry candidate problem)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_${target} PRIVATE arcverify::verify arcverify_warnings)
endforeach()
add_custom_target(fuzz_targets DEPENDS fuzz_grid fuzz_results fuzz_manifest fuzz_registry
                                       fuzz_candidate fuzz_problem)
