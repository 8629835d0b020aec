# Precompiled headers. Parsing the third-party headers is a large part of every translation unit's
# compile time on a 2-core CI machine (measured with g++ -fsyntax-only on a file that includes only
# the header: gtest/gtest.h 4.0 s, Eigen/Dense 4.8 s, against 15-55 s for a whole unit test at -O3),
# and the 47 unit tests parse both again each. Each group below is compiled once and reused by every
# target of the group (REUSE_FROM), which requires the group's compile flags to be the targets'.
# A group holds headers its targets depend on (Eigen for the engine's targets; GoogleTest and Eigen
# for the tests, where only the kernels' tests do not link Eigen). A file that forgets a header still
# builds with the groups, so a build with -DROTORSWEEP_PCH=OFF is the check that a file includes what
# it uses: scripts/test --sanitize builds its ThreadSanitizer build so, which covers the engine, the
# runner and the command as one unit (sweeps/CMakeLists.txt says why), not the tests or the benchmarks.
option(ROTORSWEEP_PCH "Precompile the standard-library, Eigen and GoogleTest headers" ON)

set(RS_PCH_STD <algorithm> <array> <cmath> <cstddef> <cstdint> <limits> <memory> <numbers> <optional>
               <span> <stdexcept> <string> <string_view> <utility> <vector>)

# rs_pch_group(NAME HEADERS <h>... LINKS <target>...): a precompiled header of HEADERS, compiled with
# the usage requirements of LINKS.
function(rs_pch_group name)
  if(NOT ROTORSWEEP_PCH)
    return()
  endif()
  cmake_parse_arguments(PARSE_ARGV 1 G "" "" "HEADERS;LINKS")
  add_library(${name} OBJECT ${CMAKE_SOURCE_DIR}/cmake/pch_anchor.cpp)
  target_link_libraries(${name} PRIVATE ${G_LINKS})
  target_precompile_headers(${name} PRIVATE ${G_HEADERS})
endfunction()

# rs_use_pch(GROUP <target>...): the targets reuse GROUP's precompiled header.
function(rs_use_pch group)
  if(NOT ROTORSWEEP_PCH)
    return()
  endif()
  foreach(t ${ARGN})
    target_precompile_headers(${t} REUSE_FROM ${group})
  endforeach()
endfunction()
