# The sweep layer: specs and plans (spec/), the runner (runner/), and the rotorsweep command, whose
# sub-commands each live in cli/cmd_*.cpp.
add_subdirectory(spec)
add_subdirectory(runner)
file(GLOB RS_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(rotorsweep ${RS_CLI_SOURCES})
target_link_libraries(rotorsweep PRIVATE rs_runner rs_engine CLI11::CLI11 TBB::tbb)
add_dependencies(rotorsweep version_header)
# `run --mpi` (cli/mpi_session.hpp) with Debian's OpenMPI where it is installed (scripts/setup installs
# it). The sanitizer builds leave it out: their tests run no MPI job, and OpenMPI's own allocations
# would be reported as leaks.
find_package(MPI COMPONENTS CXX QUIET)
if(MPI_CXX_FOUND AND NOT ROTORSWEEP_SANITIZE AND NOT ROTORSWEEP_TSAN)
  target_link_libraries(rotorsweep PRIVATE MPI::MPI_CXX)
  target_compile_definitions(rotorsweep PRIVATE RS_HAVE_MPI)
  message(STATUS "rotorsweep: run --mpi with ${MPI_CXX_LIBRARIES}")
else()
  message(STATUS "rotorsweep: built without MPI (run --mpi is exit 2)")
endif()
rs_use_pch(rs_pch_engine rotorsweep)
# Every cli/ file includes CLI11, whose header compiles its validator objects and parser into each
# translation unit (g++ -O3 on a file holding only the #include: 16.6 s, 5.8 s of it parsing). Built as
# one unit, the command costs 45 s of CPU instead of 166 s (measured here; in the ThreadSanitizer build
# without precompiled headers, the include check, 208 s for its 7 files on their own). The include
# check therefore sees the command as one unit: a cli/ file may lean on an earlier one's includes, and
# on the standard library, which CLI11 includes for all of them anyway.
set_target_properties(rotorsweep PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
