# Bundles and their reproduction (docs/design.md §4.8): a finished run packed as one checked
# archive with the machine it ran on, and the archive re-run here, result by result. Below
# reports (the documents of a reproduction are rendered there), above sweep (it re-runs the
# recorded grid with the sweep) and compare (the checks' tolerances).
# SHA-256 from OpenSSL's EVP and tar.gz from libarchive, both in process (Debian: libssl-dev,
# libarchive-dev): no reliance on the tools on PATH, archives written byte for byte the same
# for the same files (fixed owners and times), and extraction with libarchive's guards against
# absolute paths, `..` and links.
find_package(OpenSSL 1.1 REQUIRED COMPONENTS Crypto)
find_package(LibArchive 3.4 REQUIRED)
arcverify_library(bundle SOURCES
  src/sha256sums.cpp
  src/archive.cpp
  src/environment.cpp
  src/bundle.cpp
  src/pair_positions.cpp
  src/ordered_results.cpp
  src/result_match.cpp
  src/reproduce.cpp
  PUBLIC arcverify::sweep arcverify::results
  PRIVATE fmt::fmt arcverify::compare OpenSSL::Crypto LibArchive::LibArchive)

# The build as configured, for environment.json: the flags every target compiles with (the
# global ones, the build type's, and the house options of arcverify_warnings), the compiler.
string(TOUPPER "${CMAKE_BUILD_TYPE}" ARCVERIFY_BUILD_TYPE_UPPER)
get_target_property(ARCVERIFY_HOUSE_OPTIONS arcverify_warnings INTERFACE_COMPILE_OPTIONS)
list(JOIN ARCVERIFY_HOUSE_OPTIONS " " ARCVERIFY_HOUSE_OPTIONS_TEXT)
target_compile_definitions(arcverify_bundle PRIVATE
  "ARCVERIFY_BUILD_TYPE=\"${CMAKE_BUILD_TYPE}\""
  "ARCVERIFY_CXX_FLAGS=\"${CMAKE_CXX_FLAGS}\""
  "ARCVERIFY_CXX_FLAGS_OF_TYPE=\"${CMAKE_CXX_FLAGS_${ARCVERIFY_BUILD_TYPE_UPPER}}\""
  "ARCVERIFY_HOUSE_OPTIONS=\"${ARCVERIFY_HOUSE_OPTIONS_TEXT}\""
  "ARCVERIFY_CXX_COMPILER=\"${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION} (${CMAKE_CXX_COMPILER})\"")
