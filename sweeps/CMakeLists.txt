# The sweep layer: specs and plans (spec/), the runner (runner/), and the rotorsweep command, whose
# sub-commands each live in cli/cmd_*.cpp.
add_subdirectory(spec)
add_subdirectory(runner)
file(GLOB RS_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(rotorsweep ${RS_CLI_SOURCES})
target_link_libraries(rotorsweep PRIVATE rs_runner rs_engine CLI11::CLI11 TBB::tbb)
add_dependencies(rotorsweep version_header)
rs_use_pch(rs_pch_engine rotorsweep)
