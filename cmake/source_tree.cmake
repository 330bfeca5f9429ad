# What kind of source tree SRC is, for what needs git (the revision, the tracked-file list):
#   git      a git work tree whose top is SRC (a clone, a worktree): ask git
#   release  no such work tree, but the MANIFEST and REVISION that scripts/dist writes into a
#            release tarball: read them
#   none     neither (a bare `git archive`, a copy): the revision is "unknown" and the tree's
#            file list cannot be known
# A release unpacked inside some other repository is a release: git's answer there would be the
# other repository's.
#   arcverify_source_tree(<src> <out-var>)
function(arcverify_source_tree src out)
  set(kind none)
  execute_process(COMMAND git rev-parse --show-toplevel WORKING_DIRECTORY ${src}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE top OUTPUT_STRIP_TRAILING_WHITESPACE
                  ERROR_QUIET)
  file(REAL_PATH ${src} src_real)
  if(rc EQUAL 0 AND top)
    file(REAL_PATH ${top} top_real)
  endif()
  if(rc EQUAL 0 AND top_real STREQUAL src_real)
    set(kind git)
  elseif(EXISTS ${src}/MANIFEST AND EXISTS ${src}/REVISION)
    set(kind release)
  endif()
  set(${out} ${kind} PARENT_SCOPE)
endfunction()
