# Writes the command's generated documents (cmake/man_page.cmake runs it at build time):
#   cmake -DWHAT=completion -DEXE=<arcverify> -DOUT=<file> -P cli_docs.cmake
#   cmake -DWHAT=man -DEXE=<arcverify> -DHELP2MAN=<help2man> -DOUT=<file> -P cli_docs.cmake
# The man page: help2man formats `arcverify --help` and `--version`; a section SUBCOMMANDS,
# included, holds the --help of every subcommand at every depth, found by the subcommand lists
# the help itself prints. Each file is written whole or not at all.
function(run_help out)
  execute_process(COMMAND ${EXE} ${ARGN} --help RESULT_VARIABLE rc OUTPUT_VARIABLE text
                  ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${EXE} ${ARGN} --help failed (${rc}): ${err}")
  endif()
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

# The names under "Subcommands:" in a CLI11 help text.
function(subcommands_of text out)
  set(names "")
  set(inside FALSE)
  string(REPLACE "\n" ";" lines "${text}")
  foreach(line IN LISTS lines)
    if(line MATCHES "^Subcommands:")
      set(inside TRUE)
    elseif(inside AND line MATCHES "^  ([a-z][a-z0-9_-]*)")
      list(APPEND names ${CMAKE_MATCH_1})
    elseif(inside AND NOT line MATCHES "^ ")
      set(inside FALSE)
    endif()
  endforeach()
  set(${out} "${names}" PARENT_SCOPE)
endfunction()

# roff, literally: a backslash as \e, every line led by the zero-width \& (so that none
# starting with . or ' is a request).
function(roff_literal text out)
  string(REPLACE "\\" "\\e" text "${text}")
  string(REPLACE "\n" "\n\\&" text "${text}")
  set(${out} "\\&${text}" PARENT_SCOPE)
endfunction()

# Appends to man_sections the section of `arcverify WORDS...` and of every subcommand under it.
function(add_sections)
  run_help(text ${ARGN})
  if(ARGN)
    string(REPLACE ";" " " words "${ARGN}")
    roff_literal("${text}" literal)
    string(APPEND man_sections ".SS \"arcverify ${words}\"\n.nf\n${literal}\n.fi\n")
  endif()
  subcommands_of("${text}" subs)
  foreach(sub IN LISTS subs)
    add_sections(${ARGN} ${sub})
  endforeach()
  set(man_sections "${man_sections}" PARENT_SCOPE)
endfunction()

if(WHAT STREQUAL "completion")
  execute_process(COMMAND ${EXE} completion bash RESULT_VARIABLE rc OUTPUT_FILE ${OUT}.tmp)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${EXE} completion bash failed (${rc})")
  endif()
elseif(WHAT STREQUAL "man")
  set(man_sections "[SUBCOMMANDS]\n")
  add_sections()
  string(APPEND man_sections "[SEE ALSO]\nIn the source tree, docs/reference.md: every command, "
                        "option, result field and tolerance, the formats of a run; docs/design.md: "
                        "what each method computes, the candidate protocol.\n")
  file(WRITE ${OUT}.include "${man_sections}")
  execute_process(COMMAND ${HELP2MAN} --no-info --no-discard-stderr --section=1
                          "--name=cross-verification of the optimal arc trajectory"
                          --include=${OUT}.include --output=${OUT}.tmp ${EXE}
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "help2man failed (${rc}): ${err}")
  endif()
else()
  message(FATAL_ERROR "cli_docs.cmake: WHAT=${WHAT}: must be completion or man")
endif()
file(RENAME ${OUT}.tmp ${OUT})
