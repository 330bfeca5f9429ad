find_package(Boost 1.74 REQUIRED COMPONENTS unit_test_framework)

# A tool a test needs and the machine lacks: a warning (the test is not defined) where a developer
# builds, a configure error under CI=true, where no test may vanish or skip silently.
function(arcverify_missing_tool message)
  if("$ENV{CI}" STREQUAL "true")
    message(FATAL_ERROR "CI=true: ${message}")
  endif()
  message(WARNING "${message}")
endfunction()

# One Boost.Test program per suite; CTest runs each with its small default family. Larger
# families: build/tests/test_solver -- --count 100000 --seed 7
function(arcverify_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN} Boost::unit_test_framework arcverify_warnings)
  target_compile_definitions(${name} PRIVATE BOOST_TEST_DYN_LINK
                                             ARCVERIFY_EXE="$<TARGET_FILE:arcverify>"
                                             ARCVERIFY_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  add_test(NAME ${name} COMMAND ${name} --color_output=no --log_level=message)
  set_tests_properties(${name} PROPERTIES LABELS fast)
endfunction()

arcverify_test(test_solver arcverify::solver)
# with the methods: the reference optima inside general_poly's and general_poly_slsqp's brackets
arcverify_test(test_general_poly arcverify::verify)
arcverify_test(test_cli arcverify::verify)
add_dependencies(test_cli arcverify)
arcverify_test(test_optimizers arcverify::verify arcverify::proof)
# and the general polynomial's internal exchange (verify/methods/src/general_exchange.hpp)
target_include_directories(test_optimizers PRIVATE ${CMAKE_SOURCE_DIR}/verify/methods/src)
# every method's option table: each row's range at its ends, the defaults as results echo them
arcverify_test(test_method_options arcverify::verify)
# Ipopt's CPU clock, internal to verify/methods/src
arcverify_test(test_coarse_cpu_clock arcverify::verify)
target_include_directories(test_coarse_cpu_clock PRIVATE ${CMAKE_SOURCE_DIR}/verify/methods/src)
# and the dense KKT solver behind Ipopt's MA27 interface
arcverify_test(test_dense_kkt_solver arcverify::verify PkgConfig::IPOPT)
target_include_directories(test_dense_kkt_solver PRIVATE ${CMAKE_SOURCE_DIR}/verify/methods/src)
arcverify_test(test_sweep arcverify::verify)
# the worker pool kept open for the hunt: its rows, its workers kept, a crash costing one task
arcverify_test(test_row_pool arcverify::verify)
add_dependencies(test_sweep arcverify)
add_dependencies(test_optimizers arcverify)
# `arcverify` with test-only methods that crash and hang: a program of the tests, not a switch in
# the shipping binary.
add_executable(arcverify_with_faults fault_methods.cpp)
target_link_libraries(arcverify_with_faults PRIVATE arcverify::cli arcverify_warnings)
add_dependencies(test_sweep arcverify_with_faults)
target_compile_definitions(test_sweep PRIVATE
                           ARCVERIFY_WITH_FAULTS_EXE="$<TARGET_FILE:arcverify_with_faults>")
arcverify_test(test_compare arcverify::verify)
# and the comparison's internal order statistics (verify/compare/src/order_statistics.hpp)
target_include_directories(test_compare PRIVATE ${CMAKE_SOURCE_DIR}/verify/compare/src)
arcverify_test(test_proof arcverify::proof)
# the proof's internals (ball.hpp: a ball's ends as doubles)
target_include_directories(test_proof PRIVATE ${CMAKE_SOURCE_DIR}/verify/proof/src)
# the certified interval, as the catalogue runs it, against tests/data/lambda2_reference.csv
arcverify_test(test_reference_interval arcverify::verify arcverify::proof)
# and what a proof makes of the result (verify/methods/src/interval_verdict.hpp)
target_include_directories(test_reference_interval PRIVATE ${CMAKE_SOURCE_DIR}/verify/methods/src)
# The one --out policy, row by row of its table (verify/cli/out_policy.hpp)
arcverify_test(test_out_policy arcverify::cli)
add_dependencies(test_out_policy arcverify)
# Every flag's reproduce command, pasted from / with a PATH that lacks arcverify
arcverify_test(test_printed_commands arcverify::results)
add_dependencies(test_printed_commands arcverify)
arcverify_test(test_bad_input arcverify::solver fmt::fmt)
add_dependencies(test_bad_input arcverify)
arcverify_test(test_failure_paths arcverify::verify)
add_dependencies(test_failure_paths arcverify arcverify_with_faults)
target_compile_definitions(test_failure_paths PRIVATE
                           ARCVERIFY_WITH_FAULTS_EXE="$<TARGET_FILE:arcverify_with_faults>")
arcverify_test(test_reports arcverify::verify)
add_dependencies(test_reports arcverify)
arcverify_test(test_candidates arcverify::verify)
add_dependencies(test_candidates arcverify closed_form_c)
target_compile_definitions(test_candidates PRIVATE
                           ARCVERIFY_C_CANDIDATE="$<TARGET_FILE:closed_form_c>")
# The hunt's planted faults (tests/candidates/planted_fault.py) found, shrunk and resumed
arcverify_test(test_hunt arcverify::verify)
add_dependencies(test_hunt arcverify)
arcverify_test(test_profiles arcverify::reports)
# the report's profiles are internal to reports/profiles
target_include_directories(test_profiles PRIVATE ${CMAKE_SOURCE_DIR}/reports/profiles)
# The table of checks through JUnit, the report and summary.json (their headers in
# reports/run_report, with the document model's in reports/document)
arcverify_test(test_checks arcverify::reports)
target_include_directories(test_checks PRIVATE ${CMAKE_SOURCE_DIR}/reports/run_report
                                               ${CMAKE_SOURCE_DIR}/reports/document
                                               ${CMAKE_SOURCE_DIR}/reports/triage
                                               ${CMAKE_SOURCE_DIR}/reports/profiles)
# solve --check, reproduce commands and the triage, on a planted candidate; the triage's clock,
# internal to reports/triage
arcverify_test(test_triage arcverify::reports)
target_include_directories(test_triage PRIVATE ${CMAKE_SOURCE_DIR}/reports/triage
                                               ${CMAKE_SOURCE_DIR}/reports/run_report
                                               ${CMAKE_SOURCE_DIR}/reports/document)
add_dependencies(test_triage arcverify)
arcverify_test(test_history arcverify::reports SQLite::SQLite3)
add_dependencies(test_history arcverify)
# bundle and reproduce, checked with GNU tar and sha256sum; and reproduce's comparison in bounded
# memory, internal to verify/bundle/src
arcverify_test(test_bundle arcverify::bundle)
target_include_directories(test_bundle PRIVATE ${CMAKE_SOURCE_DIR}/verify/bundle/src)
add_dependencies(test_bundle arcverify)
# The typed run records against a run directory an earlier version wrote (tests/data/main_run).
arcverify_test(test_run_records arcverify::verify)
add_dependencies(test_run_records arcverify)

# The Python module (python/), by pytest: bit-identity with the command, its refusals, the
# DataFrames, a served candidate, examples/python/explore.py. Under CI=true a python3 without
# pytest or pandas is an error, not a skip.
if(ARCVERIFY_PYTHON)
  execute_process(COMMAND ${PYTHON_EXECUTABLE} -c "import pytest, pandas, matplotlib"
                  RESULT_VARIABLE python_test_modules OUTPUT_QUIET ERROR_QUIET)
  if(python_test_modules EQUAL 0)
    add_test(NAME python_module
             COMMAND ${PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider
                     ${CMAKE_CURRENT_SOURCE_DIR}/python)
    set_tests_properties(python_module PROPERTIES LABELS fast TIMEOUT 600 ENVIRONMENT
      "PYTHONPATH=${CMAKE_BINARY_DIR}/python;ARCVERIFY_EXE=$<TARGET_FILE:arcverify>;ARCVERIFY_SOURCE_DIR=${CMAKE_SOURCE_DIR};MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1")
  elseif("$ENV{CI}" STREQUAL "true")
    message(FATAL_ERROR "${PYTHON_EXECUTABLE} lacks pytest, pandas or matplotlib (CI=true): "
                        "install python3-pytest python3-pandas python3-matplotlib")
  else()
    message(STATUS "no pytest, pandas or matplotlib for ${PYTHON_EXECUTABLE}: no python_module test")
  endif()
endif()

# The generated bash completion and man page (cmake/man_page.cmake), used as bash and man would.
add_test(NAME cli_docs COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_docs/test_cli_docs.sh
                               ${ARCVERIFY_COMPLETION} ${ARCVERIFY_MAN_PAGE})
set_tests_properties(cli_docs PROPERTIES LABELS fast)

# cmake --install, then a consumer project's find_package(arcverify) calling the certified
# reference on the paper's example.
add_test(NAME install_consumer
         COMMAND ${CMAKE_COMMAND} -DBUILD=${CMAKE_BINARY_DIR} -DSRC=${CMAKE_SOURCE_DIR}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/install_consumer
                 -DPYTHON=$<$<BOOL:${ARCVERIFY_PYTHON}>:${PYTHON_EXECUTABLE}>
                 -DPYTHON_DIR=${ARCVERIFY_PYTHON_INSTALL_DIR} -DMAN_PAGE=$<BOOL:${HELP2MAN}>
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install/install_consumer.cmake)
set_tests_properties(install_consumer PROPERTIES TIMEOUT 300 LABELS long)

# The Debian package (cmake/package.cmake): cpack -G DEB from this tree, its contents and
# dependencies checked, lintian without an error, extracted with dpkg-deb -x into a scratch root
# whose arcverify, man page, completion and Python module are used from there. Its tools are
# dpkg-dev's and lintian (scripts/setup-debian.sh); it packages the man page and the module.
find_program(ARCVERIFY_DPKG_SHLIBDEPS dpkg-shlibdeps)
find_program(ARCVERIFY_LINTIAN lintian)
if(ARCVERIFY_SANITIZE OR ARCVERIFY_FUZZ)
  # a sanitized tree is no release: the package is the main tree's
elseif(ARCVERIFY_DPKG_SHLIBDEPS AND ARCVERIFY_LINTIAN AND ARCVERIFY_PYTHON AND HELP2MAN)
  add_test(NAME deb_package
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/release/deb_package.sh ${CMAKE_BINARY_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/deb_package ${PROJECT_VERSION} ${PYTHON_EXECUTABLE})
  set_tests_properties(deb_package PROPERTIES LABELS long TIMEOUT 600)
else()
  arcverify_missing_tool("dpkg-shlibdeps (dpkg-dev), lintian, the Python module or help2man is "
                         "missing: no deb_package test")
endif()

# The release tarball (scripts/dist) unpacked where git finds no repository, built, and its fast
# tests run there: a whole second build, so outside CI, where asked for:
#   cmake -B build -DARCVERIFY_RELEASE_TESTS=ON && ctest --test-dir build -R release_tarball
option(ARCVERIFY_RELEASE_TESTS "define the release_tarball test (label long)" OFF)
if(ARCVERIFY_RELEASE_TESTS)
  set(launchers)
  foreach(lang C CXX)
    if(CMAKE_${lang}_COMPILER_LAUNCHER)
      list(APPEND launchers -DCMAKE_${lang}_COMPILER_LAUNCHER=${CMAKE_${lang}_COMPILER_LAUNCHER})
    endif()
  endforeach()
  add_test(NAME release_tarball
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/release/release_tarball.sh ${CMAKE_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/release_tarball ${PROJECT_VERSION} ${launchers})
  set_tests_properties(release_tarball PROPERTIES LABELS long TIMEOUT 7200 RUN_SERIAL TRUE)
endif()

# scripts/nightly.sh three times on one store, the third night with a planted regression: the
# trend must mark it and the night must exit 1 (tests/nightly/three_nights.sh says what else).
add_test(NAME nightly_three_nights
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/nightly/three_nights.sh
                 ${CMAKE_SOURCE_DIR}/scripts/nightly.sh $<TARGET_FILE:arcverify_with_faults>
                 ${CMAKE_CURRENT_SOURCE_DIR}/nightly/grid.toml
                 ${CMAKE_CURRENT_BINARY_DIR}/nightly_three_nights)
set_tests_properties(nightly_three_nights PROPERTIES TIMEOUT 300 LABELS long)
# report.html, trend.html and paper.html (and the report of a 200,000-result run) opened in
# headless Chromium: plots laid out, in-page links resolve, nothing fetched, loaded within 5 s.
add_test(NAME browser_pages
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/browser/pages.py $<TARGET_FILE:arcverify>
                 ${CMAKE_CURRENT_BINARY_DIR}/browser_pages)
set_tests_properties(browser_pages PROPERTIES LABELS long TIMEOUT 900 RUN_SERIAL TRUE)
# history publish's site of a 1,000-run store crawled from index.html and opened in Chromium.
add_test(NAME browser_site
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/browser/site.py $<TARGET_FILE:arcverify>
                 $<TARGET_FILE:test_history> ${CMAKE_CURRENT_BINARY_DIR}/browser_site)
set_tests_properties(browser_site PROPERTIES LABELS long TIMEOUT 600 RUN_SERIAL TRUE)

# The job-engine recipes (examples/kubernetes, examples/htcondor) and --shard auto, by
# simulation: each task's command as the engine would run it, merged, SAME as unsharded.
add_test(NAME engine_recipes
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/engines/engines.py $<TARGET_FILE:arcverify>
                 ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/engine_recipes)
set_tests_properties(engine_recipes PROPERTIES LABELS fast TIMEOUT 120)

# The nightly recipes (examples/nightly): the systemd units verified, the cron line and the CI
# files parsed, each running scripts/nightly.sh as the test above does.
add_test(NAME nightly_recipes
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/nightly/recipes.py ${CMAKE_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/nightly_recipes)
set_tests_properties(nightly_recipes PROPERTIES LABELS fast TIMEOUT 60)

# The README's main job on the built-in default grid (2,160 cases x 12 methods; its time is
# docs/performance.md's): a clean run must exit 0 with every method and every erratum in the report.
add_test(NAME default_run
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:arcverify>
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/default_run -P ${CMAKE_CURRENT_SOURCE_DIR}/default_run.cmake)
set_tests_properties(default_run PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE LABELS long
                     FIXTURES_SETUP default_grid_run)

# Only verify/results reads a run record by key (docs/design.md §4.3), and that check can fail: a
# key read planted in a copy of the tree is caught, naming the file, the line and the key.
add_test(NAME record_reads
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/record_reads.py ${CMAKE_SOURCE_DIR})
add_test(NAME record_reads_catches_a_planted_read
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/record_reads.py --planted ${CMAKE_SOURCE_DIR})
set_tests_properties(record_reads record_reads_catches_a_planted_read PROPERTIES LABELS fast)

# docs/reference.md's generated tables are those of the built binary (scripts/doc-tables), and
# that check can fail: a copy with one block edited must be caught, naming the block.
add_test(NAME docs_current
         COMMAND python3 ${CMAKE_SOURCE_DIR}/scripts/doc-tables --check
                 --binary $<TARGET_FILE:arcverify>)
add_test(NAME docs_current_catches_an_edit
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/docs_stale.sh ${CMAKE_SOURCE_DIR}
                 $<TARGET_FILE:arcverify>)
set_tests_properties(docs_current docs_current_catches_an_edit PROPERTIES LABELS "fast;docs" TIMEOUT 300)

# The commands the docs print run as printed (scripts/doc-commands: README.md's tour, docs' "sh
# runnable" blocks, each from its file, in order, in a scratch checkout), and that check can fail:
# on a planted tour it names exactly the commands that do not do what their docs say.
if(ARCVERIFY_SANITIZE OR ARCVERIFY_FUZZ)
  # The tour runs in the main tree: its Python step needs the module, which a sanitized tree does
  # not build (python3 cannot load ASan's runtime).
elseif(ARCVERIFY_PYTHON AND HELP2MAN)
  add_test(NAME readme_tour
           COMMAND python3 ${CMAKE_SOURCE_DIR}/scripts/doc-commands --source ${CMAKE_SOURCE_DIR}
                   --build ${CMAKE_BINARY_DIR} --python ${PYTHON_EXECUTABLE})
  set_tests_properties(readme_tour PROPERTIES LABELS "fast;docs" TIMEOUT 900)
else()
  arcverify_missing_tool("the Python module or help2man is not built: no readme_tour test")
endif()
add_test(NAME readme_tour_catches_a_wrong_command
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/doc_commands_plant.sh ${CMAKE_SOURCE_DIR}
                 ${CMAKE_BINARY_DIR})
set_tests_properties(readme_tour_catches_a_wrong_command PROPERTIES LABELS "fast;docs" TIMEOUT 300)

# Every citation of docs/design.md in the tracked tree (§N, §N.M, §8 rule N; how a bare § is read:
# docs/design.md §8) names a section that exists, and that check can fail: planted citations of
# sections and a rule that do not exist are each named by file and line.
add_test(NAME design_citations COMMAND python3 ${CMAKE_SOURCE_DIR}/scripts/design-citations)
add_test(NAME design_citations_catches_a_bad_one
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/design_citations_plant.sh ${CMAKE_SOURCE_DIR})
set_tests_properties(design_citations design_citations_catches_a_bad_one PROPERTIES
                     LABELS "fast;docs" TIMEOUT 60)

# docs/evidence.md's quick sections are what today's code gives (scripts/evidence --check re-runs
# them: seeded families, the default grid, the best-possible grid, the paper, the bad input; it
# takes the default grid from default_run's output rather than sweeping it twice), and that check
# can fail: an edited quick section is caught, naming it, and the header and slow sections are not
# compared. Label evidence, outside -L fast (the whole ctest, as CI runs it, includes it).
add_test(NAME evidence_current
         COMMAND python3 ${CMAKE_SOURCE_DIR}/scripts/evidence --check --build ${CMAKE_BINARY_DIR}
                 --default-run ${CMAKE_CURRENT_BINARY_DIR}/default_run
                 --keep ${CMAKE_CURRENT_BINARY_DIR}/evidence.md)
set_tests_properties(evidence_current PROPERTIES LABELS evidence TIMEOUT 600
                     FIXTURES_REQUIRED default_grid_run)
add_test(NAME evidence_current_catches_an_edit
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/evidence_stale.sh ${CMAKE_SOURCE_DIR})
set_tests_properties(evidence_current_catches_an_edit PROPERTIES LABELS "fast;evidence")
# and records a mutation score only from a whole run of the list as it is (not stopped, not
# --only, no mutant missing or unlisted)
add_test(NAME evidence_mutation_whole
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/evidence_mutation_whole.sh ${CMAKE_SOURCE_DIR})
set_tests_properties(evidence_mutation_whole PROPERTIES LABELS "fast;evidence")

# Formatting is part of the test run: any diff against .clang-format fails it.
find_program(ARCVERIFY_CLANG_FORMAT clang-format)
if(ARCVERIFY_CLANG_FORMAT)
  file(GLOB_RECURSE ARCVERIFY_SOURCES CONFIGURE_DEPENDS
       ${CMAKE_SOURCE_DIR}/solver/*.cpp ${CMAKE_SOURCE_DIR}/solver/*.hpp
       ${CMAKE_SOURCE_DIR}/verify/*.cpp ${CMAKE_SOURCE_DIR}/verify/*.hpp
       ${CMAKE_SOURCE_DIR}/reports/*.cpp ${CMAKE_SOURCE_DIR}/reports/*.hpp
       ${CMAKE_SOURCE_DIR}/tests/*.cpp ${CMAKE_SOURCE_DIR}/tests/*.hpp
       ${CMAKE_SOURCE_DIR}/python/*.cpp ${CMAKE_SOURCE_DIR}/python/*.hpp
       ${CMAKE_SOURCE_DIR}/bench/*.cpp)
  add_test(NAME clang_format
           COMMAND ${ARCVERIFY_CLANG_FORMAT} --dry-run --Werror ${ARCVERIFY_SOURCES}
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
else()
  arcverify_missing_tool("clang-format not found: the clang_format test is not defined "
                         "(scripts/setup-debian.sh installs it)")
endif()

# clang-tidy (.clang-tidy: function size, bugprone and a few more) on every source of solver/,
# verify/ and reports/; any finding fails it. Then its function-size check shown at its boundary.
find_program(ARCVERIFY_CLANG_TIDY clang-tidy)
find_program(ARCVERIFY_RUN_CLANG_TIDY run-clang-tidy)
if(ARCVERIFY_CLANG_TIDY AND ARCVERIFY_RUN_CLANG_TIDY)
  add_test(NAME clang_tidy
           COMMAND ${ARCVERIFY_RUN_CLANG_TIDY} -p ${CMAKE_BINARY_DIR} -quiet -j 2
                   -clang-tidy-binary ${ARCVERIFY_CLANG_TIDY}
                   "${CMAKE_SOURCE_DIR}/(solver|verify|reports)/.*[.]cpp$")
  set_tests_properties(clang_tidy PROPERTIES TIMEOUT 900 LABELS lint)
  foreach(case "80;quiet" "81;fire" "100;fire")
    list(GET case 0 lines)
    list(GET case 1 expect)
    add_test(NAME clang_tidy_function_of_${lines}_lines_${expect}s
             COMMAND ${CMAKE_COMMAND} -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR} -DLINES=${lines}
                     -DEXPECT=${expect} -DCLANG_TIDY=${ARCVERIFY_CLANG_TIDY}
                     -DCONFIG=${CMAKE_SOURCE_DIR}/.clang-tidy
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/tidy/function_size.cmake)
    set_tests_properties(clang_tidy_function_of_${lines}_lines_${expect}s PROPERTIES LABELS lint)
  endforeach()
else()
  arcverify_missing_tool("clang-tidy or run-clang-tidy not found: the clang_tidy tests are not "
                         "defined (scripts/setup-debian.sh installs them)")
endif()

# The soak: built always (so it keeps compiling), run only where asked for, outside CI:
#   cmake -B build -DARCVERIFY_SOAK=ON && ctest --test-dir build -L soak --output-on-failure
# ARCVERIFY_SOAK_CASES and ARCVERIFY_SOAK_OPTIMIZER_CASES set the counts (1,000,000 and 100,000).
add_executable(arcverify_soak soak.cpp)
target_link_libraries(arcverify_soak PRIVATE arcverify::verify arcverify::reports CLI11::CLI11
                                             arcverify_warnings)
# The sanitized tree runs the fast tests alone: the main tree keeps the soak compiling, and
# the sanitized build (on CI's critical path) leaves it out.
if(ARCVERIFY_SANITIZE OR ARCVERIFY_FUZZ)
  set_target_properties(arcverify_soak PROPERTIES EXCLUDE_FROM_ALL TRUE)
endif()
option(ARCVERIFY_SOAK "define the soak test (label soak; its time: docs/evidence.md#soak)" OFF)
set(ARCVERIFY_SOAK_CASES 1000000 CACHE STRING "soak: cases for closed_form and certified")
set(ARCVERIFY_SOAK_OPTIMIZER_CASES 100000 CACHE STRING "soak: cases for every optimizer")
if(ARCVERIFY_SOAK)
  add_test(NAME soak
           COMMAND sh -c "rm -rf \"$1\" && exec \"$0\" --cases ${ARCVERIFY_SOAK_CASES} \
--optimizer-cases ${ARCVERIFY_SOAK_OPTIMIZER_CASES} --seed 1 --jobs 2 --out \"$1\""
                   $<TARGET_FILE:arcverify_soak> ${CMAKE_CURRENT_BINARY_DIR}/soak)
  set_tests_properties(soak PROPERTIES LABELS soak TIMEOUT 14400 RUN_SERIAL TRUE)
endif()

# The sanitized tree (tests/sanitized_tree.cmake): clang, ASan + UBSan, the libraries
# instrumented for libFuzzer; built once by the fixture sanitized_tree, then the fast tests run in
# it (sanitized) and every fuzz target runs from its seeds (fuzz_smoke). `ctest -L sanitize` or
# `-L fuzz` brings the fixture along. The sanitized tree defines these tests too, but runs only
# the fast label. Where clang is missing they are not defined (a failure under CI=true).
set(ARCVERIFY_FUZZ_SECONDS 20 CACHE STRING "fuzz smoke: seconds per target")
# A fixed seed: CI's smoke explores the same inputs each run, so that its verdict is the code's,
# not the draw's (an unseeded run once drew a legal grid of millions of cases, whose expansion
# under the sanitizers outlasted the hang timeout). Longer campaigns choose their own.
set(ARCVERIFY_FUZZ_SEED 1 CACHE STRING "fuzz smoke: libFuzzer's -seed")
find_program(ARCVERIFY_CLANGXX clang++)
if(ARCVERIFY_CLANGXX)
  set(sanitized_bin ${CMAKE_BINARY_DIR}/sanitized)
  add_test(NAME sanitized_tree
           COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DBIN=${sanitized_bin}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/sanitized_tree.cmake)
  set_tests_properties(sanitized_tree PROPERTIES LABELS "sanitize;fuzz" TIMEOUT 2400
                                                 PROCESSORS 2 FIXTURES_SETUP sanitized_tree)
  add_test(NAME sanitized
           COMMAND ${CMAKE_COMMAND} -DBIN=${sanitized_bin} -DCTEST=${CMAKE_CTEST_COMMAND}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/sanitized.cmake)
  set_tests_properties(sanitized PROPERTIES LABELS sanitize TIMEOUT 1800 PROCESSORS 2
                                            FIXTURES_REQUIRED sanitized_tree)
  add_test(NAME fuzz_smoke
           COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DBIN=${sanitized_bin}
                   -DSECONDS=${ARCVERIFY_FUZZ_SECONDS} -DSEED=${ARCVERIFY_FUZZ_SEED}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/smoke.cmake)
  set_tests_properties(fuzz_smoke PROPERTIES LABELS fuzz TIMEOUT 1800 PROCESSORS 2
                                             FIXTURES_REQUIRED sanitized_tree)
else()
  arcverify_missing_tool("clang++ not found: the sanitized and fuzz_smoke tests are not defined "
                         "(scripts/setup-debian.sh installs clang and libfuzzer-14-dev)")
endif()

# The README's job-array recipe (scripts/slurm-array.sbatch) on a single-node Slurm cluster the
# test starts and stops itself; skipped (77) where it cannot run (not root, no Slurm), and failed
# there under CI=true.
add_test(NAME slurm_array
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm_array.sh $<TARGET_FILE:arcverify>
                 ${CMAKE_SOURCE_DIR})
set_tests_properties(slurm_array PROPERTIES LABELS slurm TIMEOUT 600 SKIP_RETURN_CODE 77)

# The mutation list kept current (seconds): every mutant's `find` text occurs exactly once at the
# tree as it is, or the test fails naming the stale ones; and on a list stale on purpose it fires.
add_test(NAME mutants_apply COMMAND python3 ${CMAKE_SOURCE_DIR}/scripts/mutate --check)
add_test(NAME mutants_apply_fires
         COMMAND python3 ${CMAKE_SOURCE_DIR}/scripts/mutate --check
                 --list ${CMAKE_CURRENT_SOURCE_DIR}/mutations/stale.toml)
set_tests_properties(mutants_apply mutants_apply_fires PROPERTIES LABELS fast TIMEOUT 60)
set_tests_properties(mutants_apply_fires PROPERTIES WILL_FAIL TRUE)
# and the harness's copy of the tree is the tree: what is no longer tracked leaves it. Its file list
# is git's or, in a release tarball, the MANIFEST that scripts/dist writes from git's; the test
# release_manifest holds the two (and REVISION, the revision's stand-in) equal: from a clone it
# makes a tarball and reads it back, in a release it reads the release. A tree with neither (a
# bare `git archive`) has no list to copy: no such tests there, a configure error under CI=true.
include(${CMAKE_SOURCE_DIR}/cmake/source_tree.cmake)
arcverify_source_tree(${CMAKE_SOURCE_DIR} arcverify_tree)
if(arcverify_tree STREQUAL "none")
  arcverify_missing_tool("${CMAKE_SOURCE_DIR} is neither a git work tree nor a release with "
                         "MANIFEST and REVISION (scripts/dist makes one): no mutate_scratch_in_sync "
                         "or release_manifest test")
else()
  add_test(NAME mutate_scratch_in_sync
           COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/mutate_scratch_in_sync.py ${CMAKE_SOURCE_DIR})
  add_test(NAME release_manifest
           COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/release/release_manifest.py
                   ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/release_manifest)
  set_tests_properties(mutate_scratch_in_sync release_manifest PROPERTIES LABELS fast TIMEOUT 60)
endif()

# The mutation harness (label mutation, outside CI: a rebuild and the room's suites per mutant,
# every fast test for a survivor; scripts/mutate --report FILE.json keeps the score):
#   cmake -B build -DARCVERIFY_MUTATE=ON && ctest --test-dir build -L mutation --output-on-failure
option(ARCVERIFY_MUTATE "define the mutation test (label mutation)" OFF)
if(ARCVERIFY_MUTATE)
  add_test(NAME mutation COMMAND python3 ${CMAKE_SOURCE_DIR}/scripts/mutate --scratch
                                 ${CMAKE_CURRENT_BINARY_DIR}/mutate)
  set_tests_properties(mutation PROPERTIES LABELS mutation TIMEOUT 14400 RUN_SERIAL TRUE)
endif()
