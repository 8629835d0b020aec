find_package(GTest REQUIRED)
include(GoogleTest)
# One test executable per file. A file named <module>_<topic>.cpp links rs_<module>, so a module's
# tests build without the rest of the engine; kernels_*.cpp link rs_kernels.
file(GLOB RS_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
set(RS_UNIT_TEST_TARGETS "")
foreach(file ${RS_UNIT_TESTS})
  get_filename_component(name ${file} NAME_WE)
  string(REGEX MATCH "^[a-z]+" module ${name})
  add_executable(test_${name} ${file})
  if(module STREQUAL "kernels")
    target_link_libraries(test_${name} PRIVATE rs_kernels GTest::gtest_main)
  else()
    target_link_libraries(test_${name} PRIVATE rs_${module} GTest::gtest_main)
  endif()
  target_include_directories(test_${name} PRIVATE ${CMAKE_SOURCE_DIR})
  gtest_discover_tests(test_${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
  # The kernels' tests again with the AVX2 code pinned (kernels/simd_archs.hpp): on a CPU with
  # AVX-512 the run above tests only the AVX-512 code, and the AVX2 code is what other machines run.
  if(module STREQUAL "kernels")
    add_test(NAME ${name}.avx2 COMMAND test_${name})
    set_tests_properties(${name}.avx2 PROPERTIES LABELS unit ENVIRONMENT ROTORSWEEP_SIMD=avx2)
  endif()
  list(APPEND RS_UNIT_TEST_TARGETS test_${name})
endforeach()
add_custom_target(unit_tests DEPENDS ${RS_UNIT_TEST_TARGETS})
rs_pch_group(rs_pch_tests HEADERS ${RS_PCH_STD} <Eigen/Dense> <gtest/gtest.h> LINKS Eigen3::Eigen GTest::gtest)
rs_use_pch(rs_pch_tests ${RS_UNIT_TEST_TARGETS})
# A test file's own code (set-ups, assertions, reference formulas) is compiled at -O0 in every build
# type; the engine libraries it links keep the build's optimisation (Release: -O3), so what is tested
# is what users run. At -O3 the test files were 45 % of a Release build's compile time
# (test_control_saturation: 48 s of CPU at -O3, 36 s at -O1). Release, the unit tests' build: 172 s
# at -O1, 150 s at -O0; their run: 39 s and 37 s (measured in one session). In the ASan build they
# also take ASan's checks as calls (CMakeLists.txt). The precompiled header shares their flags.
foreach(t ${RS_UNIT_TEST_TARGETS})
  target_compile_options(${t} PRIVATE ${RS_TEST_COMPILE_OPTIONS})
endforeach()
if(ROTORSWEEP_PCH)
  target_compile_options(rs_pch_tests PRIVATE ${RS_TEST_COMPILE_OPTIONS})
endif()

# Command-line tests run the real binary (exit codes, JSON, messages): tests/cli/<name>.sh BIN SRC.
# A script whose header says "# ctest label: sweep" also gets the label `sweep`: the sweep runner's
# tests, which the sanitizer builds run too (scripts/test --sanitize).
file(GLOB RS_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.sh)
foreach(t ${RS_CLI_TESTS})
  get_filename_component(name ${t} NAME_WE)
  add_test(NAME cli.${name} COMMAND bash ${t} $<TARGET_FILE:rotorsweep> ${CMAKE_SOURCE_DIR})
  file(STRINGS ${t} sweep_label REGEX "^# ctest label: sweep$")
  if(sweep_label)
    set_tests_properties(cli.${name} PROPERTIES LABELS "cli;sweep")
  else()
    set_tests_properties(cli.${name} PROPERTIES LABELS cli)
  endif()
endforeach()
