# The Debian package, made by CPack from the build tree (docs/design.md §9, "The Debian package"):
#   cd build && cpack -G DEB        ->  build/arcverify_VERSION_ARCH.deb
# It holds the install component `arcverify` (the command, the solver library with its headers
# and CMake package, the bash completion, the docs and examples; cmake/install.cmake) and the
# component `debian`, which only the package installs: the man page gzipped, the Python module in
# Debian's python3 path (lib/python3/dist-packages, whatever prefix the tree was configured for),
# the copyright file and the Debian changelog (cmake/debian/). What `cmake --install` alone puts
# in place (the man page as it is, the module in ARCVERIFY_PYTHON_INSTALL_DIR) is not in it.
# Its shared-library dependencies are dpkg-shlibdeps's (dpkg-dev); python3 of the module's
# version and gnuplot (the plots) are added, pandas (the module's readers) recommended, and what
# a project building on the library needs suggested.
set(ARCVERIFY_DEBIAN_DIR ${CMAKE_SOURCE_DIR}/cmake/debian)
file(STRINGS ${ARCVERIFY_DEBIAN_DIR}/changelog changelog_head LIMIT_COUNT 1)
if(NOT changelog_head MATCHES "^arcverify \\(${PROJECT_VERSION}\\) ")
  message(FATAL_ERROR "cmake/debian/changelog starts with \"${changelog_head}\": its first entry "
                      "must be version ${PROJECT_VERSION}, the project's (CMakeLists.txt)")
endif()

# Files only the package carries, gzipped as Debian's policy wants (-n: no name or time stamp,
# so the same input gives the same bytes).
set(debian_gz ${CMAKE_BINARY_DIR}/debian)
set(gz_outputs ${debian_gz}/changelog.gz ${debian_gz}/CHANGELOG.md.gz)
set(gz_inputs ${ARCVERIFY_DEBIAN_DIR}/changelog ${CMAKE_SOURCE_DIR}/CHANGELOG.md)
if(ARCVERIFY_MAN_PAGE)
  list(APPEND gz_outputs ${debian_gz}/arcverify.1.gz)
  list(APPEND gz_inputs ${ARCVERIFY_MAN_PAGE})
endif()
foreach(out in IN ZIP_LISTS gz_outputs gz_inputs)
  add_custom_command(OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${debian_gz}
    COMMAND sh -c "gzip -9n -c \"$0\" > \"$1\"" ${in} ${out}
    DEPENDS ${in}
    VERBATIM)
endforeach()
add_custom_target(arcverify_debian_files ALL DEPENDS ${gz_outputs})

set(debian COMPONENT debian EXCLUDE_FROM_ALL)
install(FILES ${ARCVERIFY_DEBIAN_DIR}/copyright ${debian_gz}/changelog.gz
              ${debian_gz}/CHANGELOG.md.gz
        DESTINATION ${CMAKE_INSTALL_DOCDIR} ${debian})
if(ARCVERIFY_MAN_PAGE)
  install(FILES ${debian_gz}/arcverify.1.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 ${debian})
endif()
set(depends "gnuplot-nox | gnuplot")
if(ARCVERIFY_PYTHON)
  set(debian_python lib/python3/dist-packages/arcverify)
  install(TARGETS arcverify_python_core LIBRARY DESTINATION ${debian_python} ${debian})
  install(DIRECTORY ${CMAKE_SOURCE_DIR}/python/arcverify/ DESTINATION ${debian_python} ${debian}
          FILES_MATCHING PATTERN "*.py" PATTERN "__pycache__" EXCLUDE)
  # The compiled module is for one minor version of Python.
  set(py ${PYTHON_VERSION_MAJOR}.${PYTHON_VERSION_MINOR})
  math(EXPR next_minor "${PYTHON_VERSION_MINOR} + 1")
  string(PREPEND depends
         "python3 (>= ${py}~), python3 (<< ${PYTHON_VERSION_MAJOR}.${next_minor}), ")
  set(CPACK_DEBIAN_PACKAGE_RECOMMENDS python3-pandas)
endif()

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME arcverify)
set(CPACK_PACKAGE_VENDOR "the arcverify authors")
set(CPACK_PACKAGE_CONTACT
    "Arcverify maintainers <maintainers@users.noreply.arcverify.example>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "cross-verification of a closed-form optimal arc trajectory")
# The long description: lines of at most 80 characters (lintian).
set(CPACK_PACKAGE_DESCRIPTION
    "arcverify checks a published closed-form optimal trajectory on an arc of a
circle against a certified reference (proved in ball arithmetic) and against
Ipopt and NLopt on the same problem, and checks implementations of one's own
in any language. It sweeps grids of cases, reports each method's agreement
with the reference and its feasibility on the continuous interval, and keeps
a history of nightly runs with their trend. The package holds the command,
its man page and bash completion, the arcverify Python module, the solver
library with its CMake package, and the documentation and examples.")
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_GROUPING ALL_COMPONENTS_IN_ONE)
set(CPACK_COMPONENTS_ALL arcverify debian)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "${depends}")
# find_package(arcverify) needs what the solver's headers include (arcverifyConfig.cmake.in)
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "libboost-dev, libeigen3-dev")
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
set(CPACK_STRIP_FILES ON)
include(CPack)

# The source release is scripts/dist's (from git, with MANIFEST and REVISION), not CPack's:
#   cmake --build build --target dist   ->  build/arcverify-VERSION.tar.gz
add_custom_target(dist COMMAND python3 ${CMAKE_SOURCE_DIR}/scripts/dist --out ${CMAKE_BINARY_DIR}
                  COMMENT "the release tarball (scripts/dist)" VERBATIM)
