# Google Benchmark programs (not tests): median time per call of each method on fixed cases.
find_package(benchmark REQUIRED)
add_executable(bench_methods bench_methods.cpp)
target_link_libraries(bench_methods PRIVATE arcverify::verify arcverify::proof benchmark::benchmark
                                            arcverify_warnings)
target_compile_definitions(bench_methods PRIVATE
                           ARCVERIFY_C_CANDIDATE="$<TARGET_FILE:closed_form_c>"
                           ARCVERIFY_REGISTRY="${CMAKE_SOURCE_DIR}/reports/known_findings.toml")
add_dependencies(bench_methods closed_form_c)
# and the general family's formulation and SLSQP solve (verify/methods/src), for BM_prove_bracket
target_include_directories(bench_methods PRIVATE ${CMAKE_SOURCE_DIR}/verify/methods/src)
