# The man page and the bash completion, both generated at build time from the built command, so
# neither can drift from it:
#   build/arcverify.1                 help2man on `arcverify --help`, with a section of every
#                                     subcommand's --help (cmake/cli_docs.cmake)
#   build/arcverify.bash-completion   `arcverify completion bash`
# cmake --install puts them in share/man/man1/arcverify.1 and
# share/bash-completion/completions/arcverify. help2man is Debian's help2man; under CI=true a
# missing one is an error.
find_program(HELP2MAN help2man)
if(NOT HELP2MAN AND "$ENV{CI}" STREQUAL "true")
  message(FATAL_ERROR "help2man not found (CI=true): install help2man (scripts/setup-debian.sh)")
endif()

set(ARCVERIFY_COMPLETION ${CMAKE_BINARY_DIR}/arcverify.bash-completion)
add_custom_command(OUTPUT ${ARCVERIFY_COMPLETION}
  COMMAND ${CMAKE_COMMAND} -DWHAT=completion -DEXE=$<TARGET_FILE:arcverify>
          -DOUT=${ARCVERIFY_COMPLETION} -P ${CMAKE_SOURCE_DIR}/cmake/cli_docs.cmake
  DEPENDS arcverify ${CMAKE_SOURCE_DIR}/cmake/cli_docs.cmake
  COMMENT "bash completion of arcverify"
  VERBATIM)
add_custom_target(arcverify_completion ALL DEPENDS ${ARCVERIFY_COMPLETION})
install(FILES ${ARCVERIFY_COMPLETION} DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
        RENAME arcverify COMPONENT arcverify)

if(HELP2MAN)
  set(ARCVERIFY_MAN_PAGE ${CMAKE_BINARY_DIR}/arcverify.1)
  add_custom_command(OUTPUT ${ARCVERIFY_MAN_PAGE}
    COMMAND ${CMAKE_COMMAND} -DWHAT=man -DEXE=$<TARGET_FILE:arcverify> -DHELP2MAN=${HELP2MAN}
            -DOUT=${ARCVERIFY_MAN_PAGE} -P ${CMAKE_SOURCE_DIR}/cmake/cli_docs.cmake
    DEPENDS arcverify ${CMAKE_SOURCE_DIR}/cmake/cli_docs.cmake
    COMMENT "man page of arcverify (help2man)"
    VERBATIM)
  add_custom_target(arcverify_man_page ALL DEPENDS ${ARCVERIFY_MAN_PAGE})
  install(FILES ${ARCVERIFY_MAN_PAGE} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
else()
  message(STATUS "help2man not found: no man page")
endif()
