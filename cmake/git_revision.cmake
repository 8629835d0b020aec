# Writes OUT from IN with the source tree's git revision, at every build (the version_header target),
# so that a result never names the revision of an earlier configure. A tree with uncommitted changes
# to tracked files gets "+uncommitted-changes", as scripts/bench says. OUT is rewritten only when it
# changes: an unchanged revision recompiles nothing.
# Arguments: -DSRC=<source dir> -DIN=<version.hpp.in> -DOUT=<header> -DPROJECT_VERSION=<x.y.z>
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${SRC}
                OUTPUT_VARIABLE ROTORSWEEP_GIT_REV OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET
                RESULT_VARIABLE rev_status)
if(NOT rev_status EQUAL 0 OR NOT ROTORSWEEP_GIT_REV)
  set(ROTORSWEEP_GIT_REV "unknown")
else()
  execute_process(COMMAND git status --porcelain --untracked-files=no WORKING_DIRECTORY ${SRC}
                  OUTPUT_VARIABLE changes OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(changes)
    string(APPEND ROTORSWEEP_GIT_REV "+uncommitted-changes")
  endif()
endif()
configure_file(${IN} ${OUT}.new @ONLY)
file(COPY_FILE ${OUT}.new ${OUT} ONLY_IF_DIFFERENT)
file(REMOVE ${OUT}.new)
