# The result cube (declarative schema, writer, reader, merge). Filled in by the sweeps issue.
file(GLOB RS_SCHEMA_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(RS_SCHEMA_SOURCES)
  add_library(rs_results_schema STATIC ${RS_SCHEMA_SOURCES})
  target_include_directories(rs_results_schema PUBLIC ${CMAKE_SOURCE_DIR} ${HDF5_INCLUDE_DIRS})
  target_link_libraries(rs_results_schema PUBLIC ${HDF5_LIBRARIES} ${HDF5_HL_LIBRARIES})
endif()

# The cube's own tests: a gtest round trip and a real xarray/netCDF reader opening a demo cube.
if(RS_SCHEMA_SOURCES)
  add_executable(cube_demo ${CMAKE_CURRENT_SOURCE_DIR}/tools/cube_demo.cpp)
  target_link_libraries(cube_demo PRIVATE rs_results_schema)
  if(ROTORSWEEP_TESTS)
    enable_testing()
    find_package(GTest REQUIRED)
    include(GoogleTest)
    add_executable(test_results_cube ${CMAKE_SOURCE_DIR}/tests/unit_results/cube_writer.cpp)
    target_link_libraries(test_results_cube PRIVATE rs_results_schema GTest::gtest_main)
    target_compile_options(test_results_cube PRIVATE -O1)  # as every test file: tests/CMakeLists.txt
    gtest_discover_tests(test_results_cube DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
    add_test(NAME cube.xarray_interop
             COMMAND bash ${CMAKE_SOURCE_DIR}/tests/unit_results/xarray_interop.sh $<TARGET_FILE:cube_demo>)
    set_tests_properties(cube.xarray_interop PROPERTIES LABELS interop)
  endif()
endif()
