# Sweep specs, sampling designs and the Plan (no threads, no HDF5): linked by the rotorsweep command
# and by tests/unit/sweep_*.cpp.
file(GLOB RS_SWEEP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(rs_sweep STATIC ${RS_SWEEP_SOURCES})
target_include_directories(rs_sweep PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(rs_sweep PUBLIC rs_config rs_control)
add_dependencies(rs_sweep version_header)
rs_use_pch(rs_pch_engine rs_sweep)
