cmake_minimum_required(VERSION 3.25)
project(arcverify VERSION 0.3.0 LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ARCVERIFY_BUILD_TESTS "Build the Boost.Test suites" ON)
option(ARCVERIFY_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(ARCVERIFY_WERROR "Treat compiler warnings as errors" OFF)

# Sanitized builds: AddressSanitizer and UndefinedBehaviorSanitizer on every target, any report
# fatal (g++ or clang). The tests' sanitized tree (tests/sanitized_tree.cmake) is an
# ARCVERIFY_FUZZ tree, which implies this, so that one build serves the tests and the fuzzing.
option(ARCVERIFY_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# libFuzzer targets (tests/fuzz): clang only, with ASan and UBSan; the rest of the tree is
# instrumented for coverage.
option(ARCVERIFY_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
if(ARCVERIFY_SANITIZE OR ARCVERIFY_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -g1)
  add_link_options(-fsanitize=address,undefined)
endif()
if(ARCVERIFY_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "ARCVERIFY_FUZZ needs clang: configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# The Python module (python/): built by default where pybind11 is (Debian's pybind11-dev);
# under CI=true a missing pybind11 is an error, not a silent skip. Not in sanitized or fuzz
# trees: python3 cannot load a module built with ASan's runtime.
option(ARCVERIFY_PYTHON "Build the arcverify Python module (needs pybind11)" ON)
if(ARCVERIFY_SANITIZE OR ARCVERIFY_FUZZ)
  set(ARCVERIFY_PYTHON OFF)
endif()
if(ARCVERIFY_PYTHON)
  # Debian's python3 (its pandas, pytest, matplotlib), not the first python3 on PATH: a pyenv
  # shim there may name an interpreter without them. -DPYTHON_EXECUTABLE=... chooses another.
  if(NOT PYTHON_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python of the arcverify module")
  endif()
  find_package(pybind11 2.6 CONFIG)
  if(NOT pybind11_FOUND)
    if("$ENV{CI}" STREQUAL "true")
      message(FATAL_ERROR "pybind11 not found (CI=true): install pybind11-dev python3-pybind11 "
                          "(scripts/setup-debian.sh), or configure with -DARCVERIFY_PYTHON=OFF")
    endif()
    message(STATUS "pybind11 not found: the Python module is not built")
    set(ARCVERIFY_PYTHON OFF)
  endif()
endif()
if(ARCVERIFY_PYTHON)
  # The module is a shared object holding the static libraries; without semantic interposition
  # the code of -fPIC is the code of -fPIE (calls inside a library stay direct and inlinable).
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  add_compile_options(-fno-semantic-interposition)
endif()

include(GNUInstallDirs)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Every target of ours gets these; -ffp-contract=off keeps results identical across compilers
# (no fused multiply-add unless written).
add_library(arcverify_warnings INTERFACE)
target_compile_options(arcverify_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                                                    -ffp-contract=off)
if(ARCVERIFY_WERROR)
  target_compile_options(arcverify_warnings INTERFACE -Werror)
endif()

# One library target per folder (docs/design.md §8 rule 1): arcverify_NAME with the alias arcverify::NAME,
# its include/ public, the warnings above private.
#   arcverify_library(NAME SOURCES a.cpp ... [PUBLIC targets...] [PRIVATE targets...])
function(arcverify_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  add_library(arcverify_${name} ${ARG_SOURCES})
  add_library(arcverify::${name} ALIAS arcverify_${name})
  target_include_directories(arcverify_${name} PUBLIC
                             $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                             $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(arcverify_${name} PUBLIC ${ARG_PUBLIC}
                                          PRIVATE arcverify_warnings ${ARG_PRIVATE})
endfunction()

find_package(Boost 1.74 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
# LAPACK's dsytrf/dsytrs: the dense KKT solver behind Ipopt's MA27 slot (verify/methods)
find_package(LAPACK REQUIRED)
find_package(NLopt 2.7 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 2.1 REQUIRED)
find_package(fmt 9 REQUIRED)
find_package(tomlplusplus 3 REQUIRED)
find_package(SQLite3 3.31 REQUIRED)

add_subdirectory(solver)
add_subdirectory(verify)
add_subdirectory(reports)
# The command line sits on top of everything (it lives in verify/cli, as the layout asks).
add_subdirectory(verify/cli)
if(ARCVERIFY_PYTHON)
  add_subdirectory(python)
endif()
# The man page (help2man, from the command's own --help) and the bash completion.
include(cmake/man_page.cmake)
include(cmake/install.cmake)
# The Debian package (cpack -G DEB from the build tree).
include(cmake/package.cmake)

# The example candidates of docs/design.md §6 (the C one is built; the Python ones run as they are).
add_subdirectory(examples/candidates)

if(ARCVERIFY_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ARCVERIFY_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(ARCVERIFY_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
