# Benchmarks (scripts/bench runs them): timing programs, not tests.
file(GLOB RS_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(file ${RS_BENCH_SOURCES})
  get_filename_component(name ${file} NAME_WE)
  add_executable(${name} ${file})
  target_link_libraries(${name} PRIVATE rs_engine)
  add_dependencies(${name} version_header)
  if(name STREQUAL "bench_biot_savart")
    # Its bound on 4-lane AVX2+FMA batches is xsimd code of its own: FMA on (the top-level
    # CMakeLists.txt turns it off elsewhere), so not the engine's precompiled header.
    target_compile_options(${name} PRIVATE -mfma)
  else()
    rs_use_pch(rs_pch_engine ${name})
  endif()
endforeach()
# The cube writer alone, with the runner's baseline schema and records.
target_link_libraries(bench_cube_writer PRIVATE rs_runner)
