# `cmake --install`: the arcverify command, the solver library with its headers, and the package
# files that let another project say find_package(arcverify) and link arcverify::solver
# (tests/install builds such a consumer), the docs and the examples. The verify/ and reports/
# layers are the command's. All of it is the component `arcverify`, which the Debian package holds
# as well (cmake/package.cmake); what that package replaces (the man page, the Python module, the
# changelog) is the default component, installed by `cmake --install` alone.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set_target_properties(arcverify_solver PROPERTIES EXPORT_NAME solver)
set_target_properties(arcverify_warnings PROPERTIES EXPORT_NAME warnings)
install(TARGETS arcverify_solver arcverify_warnings EXPORT arcverifyTargets COMPONENT arcverify
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${CMAKE_SOURCE_DIR}/solver/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        COMPONENT arcverify)
install(TARGETS arcverify RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT arcverify)
install(FILES ${CMAKE_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT arcverify)
install(DIRECTORY ${CMAKE_SOURCE_DIR}/docs/ ${CMAKE_SOURCE_DIR}/examples
        DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT arcverify)
install(FILES ${CMAKE_SOURCE_DIR}/CHANGELOG.md DESTINATION ${CMAKE_INSTALL_DOCDIR})

set(ARCVERIFY_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/arcverify)
install(EXPORT arcverifyTargets NAMESPACE arcverify:: DESTINATION ${ARCVERIFY_CMAKE_DIR}
        COMPONENT arcverify)
configure_package_config_file(${CMAKE_SOURCE_DIR}/cmake/arcverifyConfig.cmake.in
                              ${CMAKE_BINARY_DIR}/arcverifyConfig.cmake
                              INSTALL_DESTINATION ${ARCVERIFY_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/arcverifyConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/arcverifyConfig.cmake
              ${CMAKE_BINARY_DIR}/arcverifyConfigVersion.cmake
        DESTINATION ${ARCVERIFY_CMAKE_DIR} COMPONENT arcverify)
