cmake_minimum_required(VERSION 3.25)
project(rotorsweep VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(ROTORSWEEP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ROTORSWEEP_TSAN "Build with ThreadSanitizer (clang; oneTBB's headers uninstrumented)" OFF)
option(ROTORSWEEP_NATIVE "Compile for the host CPU (-march=native); off gives a portable AVX2 build" OFF)
option(ROTORSWEEP_TESTS "Build the test suite" ON)
# A test file's own code is compiled at -O0 in every build type (tests/CMakeLists.txt says why).
set(RS_TEST_COMPILE_OPTIONS -O0)

add_compile_options(-Wall -Wextra)
# No implicit fused multiply-adds: gcc contracts a * b + c across statements by default (-ffp-contract=fast),
# and which products it fuses depends on how the surrounding code was inlined, so a change that keeps
# every formula moved the results' last bits (and through the trim's tolerance, the trim itself). Off,
# a result is a function of the arithmetic written, the same in the gcc and clang builds; the kernels
# ask for their FMAs explicitly (xsimd::fma). Measured: no change in the time per revolution.
add_compile_options(-ffp-contract=off)
# No FMA instructions at all outside the kernels (kernels/ and bench_biot_savart add -mfma): gcc 12
# still fuses the products of its vectoriser's complex-arithmetic patterns (vfmaddsub, vfmsubadd)
# under -ffp-contract=off. Measured in the Release binary: CoupledRhs::evaluate's dual-number products
# and Eigen's tridiagonal eigensolver (the blade modes); an edit that only moved where cos(precone)
# was computed changed the results' last bits through them.
if(ROTORSWEEP_NATIVE)
  add_compile_options(-march=native -mno-fma)
else()
  # xsimd picks its architecture at compile time; AVX2 (+FMA in the kernels) is the portable floor.
  add_compile_options(-mavx2)
endif()
if(ROTORSWEEP_SANITIZE)
  # UBSan without five of its checks, which doubled the compile time of every file that instantiates
  # Eigen's decompositions (clang -O1 on engine/control/hhc_classical.cpp: 31 s bare, 66 s with all of
  # UBSan, 31 s without these five; measured) and slowed the sanitized tests alike. What they would
  # find is found without them: a null or out-of-object access by ASan (SEGV with a stack, or a
  # bounds report, stricter than object-size), pointer arithmetic that leaves its object by ASan
  # when it is dereferenced, a misaligned Eigen fixed-size vector by the crash of its aligned load;
  # vptr checks downcasts, and ours are dynamic_cast. Kept: integer overflow, shifts, bounds,
  # float-to-int casts, division by zero, bool/enum values, unreachable code, missing returns.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=alignment,null,object-size,pointer-overflow,vptr
                      -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # ASan checks as calls into its runtime instead of inline code, for the targets whose compile time is
  # code generation and whose run time in the tests is small: the configuration and sweep layers, the
  # cube, the command and the test files (not the physics they test). Inline checks made
  # sweeps/spec/sweep_spec.cpp take 27 s (clang -O1), calls 15.5 s, no ASan 13.8 s; in the physics
  # the calls doubled the tests' time (ASan unit and sweep tests: 278 s against 125 s; measured).
  set(RS_ASAN_CALL_CHECKS "SHELL:-mllvm -asan-instrumentation-with-call-threshold=0")
  list(APPEND RS_TEST_COMPILE_OPTIONS ${RS_ASAN_CALL_CHECKS})
endif()
if(ROTORSWEEP_TSAN)
  # Debian's libtbb is not instrumented: its headers are left out of the instrumentation and the sweep
  # runner states the graph's ordering (engine/tsan_annotations.hpp). The ignorelist is clang's.
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "ROTORSWEEP_TSAN needs clang (for -fsanitize-ignorelist): configure with CC=clang CXX=clang++")
  endif()
  add_compile_options(-fsanitize=thread -fsanitize-ignorelist=${CMAKE_SOURCE_DIR}/tests/tsan_ignorelist.txt
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(xtl REQUIRED)
find_package(xsimd REQUIRED)
find_package(SUNDIALS 6 REQUIRED COMPONENTS cvode nvecserial)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
set(HDF5_PREFER_PARALLEL OFF)
find_package(HDF5 REQUIRED COMPONENTS C HL)

# Version and git revision are baked in so every result can say what produced it; the revision is
# read again at every build (cmake/git_revision.cmake), not only when CMake configures.
set(RS_VERSION_HEADER ${CMAKE_BINARY_DIR}/generated/rotorsweep/version.hpp)
set(RS_VERSION_ARGS -DSRC=${CMAKE_SOURCE_DIR} -DIN=${CMAKE_SOURCE_DIR}/engine/version.hpp.in
                    -DOUT=${RS_VERSION_HEADER} -DPROJECT_VERSION=${PROJECT_VERSION})
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/generated/rotorsweep)
execute_process(COMMAND ${CMAKE_COMMAND} ${RS_VERSION_ARGS} -P ${CMAKE_SOURCE_DIR}/cmake/git_revision.cmake)
add_custom_target(version_header ALL
                  COMMAND ${CMAKE_COMMAND} ${RS_VERSION_ARGS} -P ${CMAKE_SOURCE_DIR}/cmake/git_revision.cmake
                  BYPRODUCTS ${RS_VERSION_HEADER}
                  COMMENT "Reading the git revision")

include(cmake/precompiled_headers.cmake)
# The engine, the runner, the command and the benchmarks: every one of them already depends on Eigen.
rs_pch_group(rs_pch_engine HEADERS ${RS_PCH_STD} <Eigen/Dense> LINKS Eigen3::Eigen)

add_subdirectory(kernels)
add_subdirectory(engine)
add_subdirectory(results_schema)
add_subdirectory(sweeps)
add_subdirectory(bench)
if(RS_ASAN_CALL_CHECKS)
  foreach(t rs_config rs_sweep rs_runner rs_results_schema rotorsweep)
    target_compile_options(${t} PRIVATE ${RS_ASAN_CALL_CHECKS})
  endforeach()
endif()
if(ROTORSWEEP_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
